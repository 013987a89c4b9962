// File > Export glTF's window drawn headless: the menu item opens it with the default path.
// Its logic is tested without ImGui in tests/document/test_document_export.cpp.
#include "support/test_support.h"
#include "ui/export_panel.h"

#include <imgui.h>
#include <imgui_internal.h>

using namespace rs;

TEST(ExportPanel, TheMenuItemOpensTheWindowAndItDrawsHeadless) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("quadruped"))) << d.status();
    ASSERT_TRUE(d.build_rig());
    ExportWindow export_window;  // the window's fields are view state, not a hidden static
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini from a test
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    // A click (press, release) on the menu item, then frames of the window.
    for (int frame = 0; frame < 8; ++frame) {
        io.MousePos = ImVec2(30, 30);
        io.MouseDown[0] = frame == 2;
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::Begin("File");
        draw_export_menu_items(d, export_window);
        ImGui::End();
        draw_export_window(d, export_window);
        ImGui::Render();
    }
    const ImGuiWindow* window = ImGui::FindWindowByName("Export glTF");
    ASSERT_NE(window, nullptr);
    EXPECT_TRUE(window->Active);
    EXPECT_TRUE(export_window.open);
    EXPECT_EQ(std::string(export_window.path), default_export_path(d));
    ImGui::DestroyContext();
}
