#include "ui/window_screenshot.h"

#include "render/gl.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace rs {

Image read_window_pixels(int width, int height) {
    Image image;
    image.width = width;
    image.height = height;
    std::vector<unsigned char> rows(size_t(width) * height * 4);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    image.rgba.resize(rows.size());
    const size_t stride = size_t(width) * 4;
    for (int y = 0; y < height; ++y)  // GL's rows run bottom to top
        std::copy_n(rows.begin() + (height - 1 - y) * stride, stride, image.rgba.begin() + y * stride);
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // opaque, whatever alpha was drawn
    return image;
}

void save_screenshot_if_asked(Document& doc, int width, int height) {
    if (!ImGui::IsKeyPressed(GLFW_KEY_F12, false)) return;
    static int count = 0;
    const char* env = std::getenv("RIGSTUDIO_SCREENSHOT");
    const std::string stem = env && *env ? env : "rigstudio_screenshot";
    const std::string path = stem + std::to_string(++count) + ".png";
    try {
        const fs::path parent = fs::absolute(path).parent_path();
        if (!parent.empty()) fs::create_directories(parent);
        save_png(read_window_pixels(width, height), path);
        doc.log("screenshot " + path);
        doc.report("Screenshot saved to " + path);
    } catch (const std::exception& e) {
        doc.report(e.what(), true);
    }
}

}  // namespace rs
