// A PNG read back for pixel checks (RGB, rows top to bottom).
#pragma once
#include <glm/glm.hpp>
#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace rs::test {

struct PngImage {
    int w = 0, h = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> data{nullptr, stbi_image_free};
    // The pixel at (x, y), clamped to the image.
    glm::ivec3 at(int x, int y) const {
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        const unsigned char* p = data.get() + (size_t(y) * w + x) * 3;
        return {p[0], p[1], p[2]};
    }
};

inline PngImage load_png(const std::string& path) {
    PngImage png;
    int n = 0;
    png.data.reset(stbi_load(path.c_str(), &png.w, &png.h, &n, 3));
    return png;
}

// The untextured skin as the viewport shades it: a light, even grey (the background and the
// widgets are darker or coloured).
inline bool skin_grey(const glm::ivec3& c) { return c.r > 110 && std::abs(c.r - c.g) < 12 && std::abs(c.g - c.b) < 12; }

// The skin_grey pixels right of column `left` (the side panel's edge) and more than 30 rows
// from the top and the bottom (the menu and status bars), row by row from the top.
inline std::vector<glm::ivec2> skin_pixels(const PngImage& img, int left) {
    std::vector<glm::ivec2> out;
    for (int y = 30; y < img.h - 30; ++y)
        for (int x = left; x < img.w; ++x)
            if (skin_grey(img.at(x, y))) out.emplace_back(x, y);
    return out;
}

}  // namespace rs::test
