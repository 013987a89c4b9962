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

// Draws with `renderer` into a multisample-free FBO of the given size and reads it back.
Image render_offscreen(SceneRenderer& renderer, const WidgetSet& widgets, const Bounds& bounds, const Camera& camera,
                       int width, int height, const DrawOptions& options);

// The image as PNG file bytes (for thumbnails kept inside a project).
std::string encode_png(const Image& image);

// Writes a PNG atomically; throws InputError naming the path on failure.
void save_png(const Image& image, const std::string& path);

}  // namespace rs
