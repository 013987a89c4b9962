// File > Export glTF's window drawn headless: the menu item opens it with the default path and
// the plan of the export, and changing a choice re-plans it.
// Its logic is tested without ImGui in tests/document/test_document_export.cpp.
#include "support/test_support.h"
#include "ui/export_panel.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <chrono>
#include <thread>

using namespace rs;

TEST(ExportPanel, TheMenuItemOpensTheWindowAndItDrawsHeadless) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("quadruped"))) << d.status();
    ASSERT_TRUE(d.build_rig());
    // The plan needs the weights the build starts computing in the background.
    for (int i = 0; i < 6000 && !d.weights(); ++i) {
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(d.weights().has_value());
    ExportWindow export_window;  // the window's fields are view state, not a hidden static
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini from a test
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    auto frames = [&](int count, int click_at) {
        for (int frame = 0; frame < count; ++frame) {
            io.MousePos = ImVec2(30, 30);
            io.MouseDown[0] = frame == click_at;
            ImGui::NewFrame();
            ImGui::SetNextWindowPos(ImVec2(0, 0));
            ImGui::Begin("File");
            draw_export_menu_items(d, export_window);
            ImGui::End();
            draw_export_window(d, export_window);
            ImGui::Render();
        }
    };
    frames(8, 2);  // a click (press, release) on the menu item, then frames of the window
    const ImGuiWindow* window = ImGui::FindWindowByName("Export");
    ASSERT_NE(window, nullptr);
    EXPECT_TRUE(window->Active);
    EXPECT_TRUE(export_window.open);
    EXPECT_EQ(std::string(export_window.path), default_export_path(d));
    // The window shows the plan of this character's export: its mesh, its 40 deform joints.
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    EXPECT_EQ(export_window.report->vertices, d.scene().mesh.vertex_count());
    EXPECT_EQ(export_window.report->joints, 40u);
    EXPECT_EQ(export_window.report->influences, 4);
    EXPECT_FALSE(export_window.report->rest_pose);
    // Changing a choice re-plans: the rest pose reaches the report; 8 influences need a new
    // binding, which the window says Export will make.
    export_window.rest = true;
    frames(2, -1);
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    EXPECT_TRUE(export_window.report->rest_pose);
    export_window.influences = 8;
    frames(2, -1);
    EXPECT_FALSE(export_window.report.has_value());
    EXPECT_NE(export_window.why.find("8 influences"), std::string::npos) << export_window.why;
    EXPECT_FALSE(export_window.written.has_value());  // nothing is written before Export
    ImGui::DestroyContext();
}

// Item 6 of issue #17: with "Saved poses as animations" ticked and a long library, in a small
// window, the Export button stays inside the window and the window inside the display.
TEST(ExportPanel, TheExportButtonStaysVisibleInASmallWindow) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("biped"))) << d.status();
    ASSERT_TRUE(d.build_rig());
    for (int i = 0; i < 6000 && !d.weights(); ++i) {  // the plan (with its clips) needs the weights
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(d.weights().has_value());
    for (int i = 0; i < 12; ++i) d.add_library_pose("pose" + std::to_string(i), "");
    ExportWindow export_window;
    export_window.open = true;
    export_window.clips = true;
    std::snprintf(export_window.path, sizeof export_window.path, "%s", default_export_path(d).c_str());
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(640, 300);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    for (int frame = 0; frame < 4; ++frame) {
        ImGui::NewFrame();
        draw_export_window(d, export_window);
        ImGui::Render();
    }
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    const ImGuiWindow* window = ImGui::FindWindowByName("Export");
    ASSERT_NE(window, nullptr);
    EXPECT_LE(window->Pos.y + window->Size.y, io.DisplaySize.y);
    // Everything drawn (the last row: the Export button) ends inside the window.
    EXPECT_LE(window->DC.CursorMaxPos.y, window->Pos.y + window->Size.y);
    EXPECT_GT(window->DC.CursorMaxPos.y, window->Pos.y + 0.5f * window->Size.y);  // and it was drawn
    ImGui::DestroyContext();
}

// Issue #15: each clip has a tick box in the window, all ticked at first; the plan carries the
// ticked clips only (none ticked: no animation), and a clip made later comes ticked.
TEST(ExportPanel, OnlyTheTickedClipsArePlanned) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("biped"))) << d.status();
    ASSERT_TRUE(d.build_rig());
    for (int i = 0; i < 6000 && !d.weights(); ++i) {
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(d.weights().has_value());
    ASSERT_TRUE(d.add_clip("walk"));
    ASSERT_TRUE(d.add_clip("run", 30, 1, 20));
    ExportWindow export_window;
    export_window.open = true;
    std::snprintf(export_window.path, sizeof export_window.path, "%s", default_export_path(d).c_str());
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    auto frames = [&](int count) {
        for (int frame = 0; frame < count; ++frame) {
            ImGui::NewFrame();
            draw_export_window(d, export_window);
            ImGui::Render();
        }
    };
    frames(3);
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    EXPECT_EQ(export_window.report->animations, (std::vector<std::string>{"walk", "run"}));
    export_window.unticked = {"walk"};
    frames(2);
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    EXPECT_EQ(export_window.report->animations, (std::vector<std::string>{"run"}));
    export_window.unticked = {"walk", "run"};
    frames(2);
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    EXPECT_TRUE(export_window.report->animations.empty());
    ASSERT_TRUE(d.add_clip("idle"));
    frames(2);
    ASSERT_TRUE(export_window.report.has_value()) << export_window.why;
    EXPECT_EQ(export_window.report->animations, (std::vector<std::string>{"idle"}));
    ImGui::DestroyContext();
}
