// Rendering the scene into an off-screen framebuffer and saving it as PNG.
#pragma once
#include "render/scene_renderer.h"

#include <string>
#include <vector>

namespace rs {

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;  // rows top to bottom
};

// A colour and depth framebuffer of the given size, bound for drawing while it lives; the
// window's framebuffer is bound again when it goes.
class OffscreenTarget {
public:
    OffscreenTarget(int width, int height);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;
    Image read() const;  // the pixels drawn so far, rows top to bottom

private:
    int width_, height_;
    unsigned fbo_ = 0, color_ = 0, depth_ = 0;
};

// Draws with `renderer` into a multisample-free FBO of the given size and reads it back.
Image render_offscreen(SceneRenderer& renderer, const WidgetSet& widgets, const Bounds& bounds, const Camera& camera,
                       int width, int height, const DrawOptions& options);

// The image as PNG file bytes (for thumbnails kept inside a project).
std::string encode_png(const Image& image);

// Writes a PNG atomically; throws InputError naming the path on failure.
void save_png(const Image& image, const std::string& path);

}  // namespace rs
