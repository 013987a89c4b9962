#include "render/gpu_materials.h"

#include "render/texture_decode.h"

#include <algorithm>

namespace rs {

namespace {

// Larger textures are refused rather than resized: 8192 covers any character texture, and
// caps one texture at 256 MB of RGBA.
constexpr int kMaxTextureSide = 8192;

// The texture, or 0 when GL refused it (out of memory).
GLuint upload_srgb_texture(const DecodedTexture& image) {
    while (glGetError() != GL_NO_ERROR) {}  // earlier errors are not this upload's
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows go in as the file has them, top row first, so a glTF UV (0,0) (the image's top
    // left) samples the first row: no flip.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);  // glTF's default sampler
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (glGetError() != GL_NO_ERROR) {
        glDeleteTextures(1, &id);
        return 0;
    }
    return id;
}

std::string texture_label(const Mesh& mesh, size_t index) {
    const Texture& t = mesh.textures[index];
    return (mesh.source.empty() ? std::string("mesh") : mesh.source) + ": texture " + std::to_string(index) +
           (t.name.empty() ? "" : " '" + t.name + "'");
}

}  // namespace

void GpuMaterials::clear() {
    for (GLuint id : textures_)
        if (id) glDeleteTextures(1, &id);
    textures_.clear();
    materials_.clear();
}

std::vector<std::string> GpuMaterials::upload(const Mesh& mesh) {
    clear();
    std::vector<std::string> problems;
    GLint gl_max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &gl_max);
    const int max_side = std::min(kMaxTextureSide, std::max(gl_max, 1));
    // Only textures some material uses are decoded (a file may carry others, e.g. normal maps).
    std::vector<bool> used(mesh.textures.size(), false);
    for (const Material& m : mesh.materials)
        if (m.base_color_texture >= 0 && size_t(m.base_color_texture) < used.size()) used[m.base_color_texture] = true;
    textures_.assign(mesh.textures.size(), 0);
    for (size_t i = 0; i < mesh.textures.size(); ++i) {
        if (!used[i]) continue;
        std::string problem;
        if (const auto image = decode_texture(mesh.textures[i], max_side, problem)) {
            textures_[i] = upload_srgb_texture(*image);
            if (!textures_[i]) problem = "could not be uploaded to the GPU";
        }
        if (!problem.empty())
            problems.push_back(texture_label(mesh, i) + " " + problem + "; its materials show their colour alone");
    }
    for (const Material& m : mesh.materials) {
        GpuMaterial g;
        g.factor = m.base_color;
        if (m.base_color_texture >= 0 && size_t(m.base_color_texture) < textures_.size())
            g.texture = textures_[m.base_color_texture];
        materials_.push_back(g);
    }
    return problems;
}

const GpuMaterial* GpuMaterials::find(int material) const {
    return material >= 0 && size_t(material) < materials_.size() ? &materials_[material] : nullptr;
}

}  // namespace rs
