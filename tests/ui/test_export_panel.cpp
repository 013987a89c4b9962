// File > Export glTF's logic without a window: the plan says why it cannot export yet, the
// export binds the weights itself when the background ones are not ready, writes the current
// pose, reports to the status bar, and a failure writes nothing.
#include "core/io/gltf_load.h"
#include "support/test_support.h"
#include "ui/editor.h"
#include "ui/export_panel.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace fs = std::filesystem;
using namespace rs;

TEST(ExportPanel, PlansAndExportsTheEditorsRigInItsPose) {
    Editor e;
    ASSERT_TRUE(e.open(bundled_sample("quadruped"))) << e.status;
    ExportChoices choices;
    choices.path = test::temp_dir() + "/q.glb";
    EXPECT_EQ(fs::path(default_export_path(e)).filename(), "quadruped_rigged.glb");
    std::string why;
    EXPECT_FALSE(plan_editor_export(e, choices, &why));
    EXPECT_NE(why.find("Build the rig first"), std::string::npos) << why;
    EXPECT_FALSE(export_editor(e, choices));
    EXPECT_TRUE(e.status_is_error);
    EXPECT_FALSE(fs::exists(choices.path));

    ASSERT_TRUE(e.build_rig());
    e.cancel_weights();  // not ready: the export binds them itself
    e.pose.channels[e.rig->find_control("C_head_ctrl")].rotate = {0.0f, 35.0f, 0.0f};
    e.pose_changed();
    const auto report = export_editor(e, choices);
    ASSERT_TRUE(report) << e.status;
    EXPECT_FALSE(e.status_is_error);
    EXPECT_NE(e.status.find("exported " + choices.path), std::string::npos) << e.status;
    EXPECT_EQ(report->joints, read_gltf_skin(choices.path).names.size());
    // The head's node carries the pose.
    EXPECT_EQ(open_scene(choices.path).project.pose.controls.at("C_head_ctrl").rotate, glm::vec3(0.0f, 35.0f, 0.0f));

    // With the background weights ready, the plan is the report.
    e.start_weights();
    for (int i = 0; i < 6000 && e.weights_job; ++i) {
        e.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(e.weights.has_value()) << e.status;
    const auto plan = plan_editor_export(e, choices, &why);
    ASSERT_TRUE(plan) << why;
    EXPECT_EQ(plan->vertices, e.scene.mesh.vertex_count());

    // Moved widgets: the built rig no longer matches them, so it asks for a rebuild.
    e.scene.project.widgets.widgets[0].position.y += 0.05f;
    EXPECT_FALSE(plan_editor_export(e, choices, &why));
    EXPECT_NE(why.find("build the rig again"), std::string::npos) << why;
}

TEST(ExportPanel, AFailedExportWritesNothingAndSaysWhy) {
    Editor e;
    ASSERT_TRUE(e.open(bundled_sample("biped"))) << e.status;
    ASSERT_TRUE(e.build_rig());
    ExportChoices choices;
    choices.path = test::temp_dir() + "/missing/dir/b.glb";
    EXPECT_FALSE(export_editor(e, choices));
    EXPECT_TRUE(e.status_is_error);
    EXPECT_NE(e.status.find(choices.path), std::string::npos) << e.status;
    EXPECT_FALSE(fs::exists(fs::path(choices.path).parent_path()));
}

TEST(ExportPanel, TheMenuItemOpensTheWindowAndItDrawsHeadless) {
    Editor e;
    ASSERT_TRUE(e.open(bundled_sample("quadruped"))) << e.status;
    ASSERT_TRUE(e.build_rig());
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
        draw_export_menu_items(e);
        ImGui::End();
        draw_export_window(e);
        ImGui::Render();
    }
    const ImGuiWindow* window = ImGui::FindWindowByName("Export glTF");
    ASSERT_NE(window, nullptr);
    EXPECT_TRUE(window->Active);
    ImGui::DestroyContext();
}
