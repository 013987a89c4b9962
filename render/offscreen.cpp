#include "render/offscreen.h"

#include "core/base/atomic_write.h"
#include "render/gl.h"

#include <stb_image_write.h>

#include <algorithm>

namespace rs {

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height) {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
}

OffscreenTarget::~OffscreenTarget() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
    glDeleteFramebuffers(1, &fbo_);
}

Image OffscreenTarget::read() const {
    Image image{width_, height_, std::vector<unsigned char>(size_t(width_) * height_ * 4)};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL rows go bottom to top; images top to bottom.
    const size_t row = size_t(width_) * 4;
    for (int y = 0; y < height_ / 2; ++y)
        std::swap_ranges(image.rgba.begin() + y * row, image.rgba.begin() + (y + 1) * row,
                         image.rgba.begin() + (height_ - 1 - y) * row);
    return image;
}

Image render_offscreen(SceneRenderer& renderer, const WidgetSet& widgets, const Bounds& bounds, const Camera& camera,
                       int width, int height, const DrawOptions& options) {
    const OffscreenTarget target(width, height);
    renderer.draw(widgets, bounds, camera, width, height, options);
    return target.read();
}

std::string encode_png(const Image& image) {
    std::string bytes;
    auto append = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    };
    stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4);
    return bytes;
}

void save_png(const Image& image, const std::string& path) { write_file_atomic(path, encode_png(image)); }

}  // namespace rs
