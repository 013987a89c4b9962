#include "ui/thumbnail_textures.h"

#include <stb_image.h>

#include <functional>

namespace rs {

ThumbnailTextures::~ThumbnailTextures() {
    for (const auto& [key, tex] : textures_) glDeleteTextures(1, &tex);
}

GLuint ThumbnailTextures::texture(const std::string& png) {
    if (png.empty()) return 0;
    const size_t key = std::hash<std::string>{}(png);
    if (const auto it = textures_.find(key); it != textures_.end()) return it->second;
    int w = 0, h = 0, n = 0;
    unsigned char* rgba = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()), &w, &h, &n, 4);
    GLuint tex = 0;
    if (rgba) {
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glBindTexture(GL_TEXTURE_2D, 0);
        stbi_image_free(rgba);
    }
    textures_[key] = tex;  // 0 remembered too: no retrying a bad image every frame
    return tex;
}

}  // namespace rs
