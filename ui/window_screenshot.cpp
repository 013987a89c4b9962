#include "ui/window_screenshot.h"

#include "render/gl.h"
#include "render/offscreen.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdlib>
#include <cstring>

namespace rs {

void save_screenshot_if_asked(Document& doc, int width, int height) {
    if (!ImGui::IsKeyPressed(GLFW_KEY_F12, false)) return;
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's rows go bottom to top; the image's top to bottom. Opaque, whatever the alpha drawn.
    std::vector<unsigned char> row(size_t(width) * 4);
    for (int y = 0; y < height / 2; ++y) {
        unsigned char* a = &image.rgba[size_t(y) * width * 4];
        unsigned char* b = &image.rgba[size_t(height - 1 - y) * width * 4];
        std::memcpy(row.data(), a, row.size());
        std::memcpy(a, b, row.size());
        std::memcpy(b, row.data(), row.size());
    }
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    const char* env = std::getenv("RIGSTUDIO_SCREENSHOT");
    const std::string path = env && *env ? env : "rigstudio_screenshot.png";
    try {
        save_png(image, path);
        doc.report("Screenshot saved to " + path);
    } catch (const std::exception& e) {
        doc.report(e.what(), true);
    }
}

}  // namespace rs
