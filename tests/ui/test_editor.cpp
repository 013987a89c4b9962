// The editor's commands as the panels and the mouse issue them: undo/redo, picking,
// dragging in the view plane or into the middle of a limb, saving, autosave, bad files.
#include "core/geom/ray.h"
#include "core/project/project.h"
#include "core/widgets/add_part.h"
#include "support/test_support.h"
#include "ui/editor.h"
#include "ui/widget_picking.h"

#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <thread>

using namespace rs;

namespace {
Editor open_sample(const std::string& name) {
    Editor e;
    EXPECT_TRUE(e.open(bundled_sample(name))) << e.status;
    return e;
}
glm::vec3 pos(const Editor& e, const std::string& name) {
    return e.scene.project.widgets.widgets[e.scene.project.widgets.find(name)].position;
}
}  // namespace

TEST(Editor, UndoAfterADragRestoresExactPositionsAndRedoReapplies) {
    Editor e = open_sample("biped");
    const int knee = e.scene.project.widgets.find("L_knee_wdg");
    const glm::vec3 before = pos(e, "L_knee_wdg"), partner_before = pos(e, "R_knee_wdg");
    e.begin_edit();  // one drag, many moves: one undo step
    for (int i = 1; i <= 10; ++i) e.move_widget(knee, before + glm::vec3(0.01f * i, 0.0f, 0.003f * i));
    e.end_edit();
    const glm::vec3 after = pos(e, "L_knee_wdg");
    EXPECT_EQ(pos(e, "R_knee_wdg"), glm::vec3(-after.x, after.y, after.z));
    e.undo();
    EXPECT_EQ(pos(e, "L_knee_wdg"), before);
    EXPECT_EQ(pos(e, "R_knee_wdg"), partner_before);
    e.redo();
    EXPECT_EQ(pos(e, "L_knee_wdg"), after);
    e.undo();
    e.undo();  // nothing more to undo: no change
    EXPECT_EQ(pos(e, "L_knee_wdg"), before);
}

TEST(Editor, PickingFindsTheWidgetUnderItsProjection) {
    Editor e = open_sample("quadruped");
    const int w = 1000, h = 700;
    const WidgetSet& set = e.scene.project.widgets;
    int checked = 0;
    for (const char* name : {"C_head_wdg", "L_hock_wdg", "C_tailTip_wdg"}) {
        const int i = set.find(name);
        const glm::vec3 s = e.camera.project(set.widgets[i].position, w, h);
        const int picked = pick_widget(set, e.scene.bounds, e.camera, glm::vec2(s), w, h);
        // The nearest widget to the eye at that pixel: the target itself, or one in front of it.
        ASSERT_GE(picked, 0);
        EXPECT_LE(e.camera.project(set.widgets[picked].position, w, h).z, s.z + 1e-6f);
        checked += picked == i;
    }
    EXPECT_GE(checked, 2);
    EXPECT_EQ(pick_widget(set, e.scene.bounds, e.camera, {2.0f, 2.0f}, w, h), -1);  // empty corner
}

TEST(Editor, DragKeepsDepthAndSnapGoesToTheMiddleOfTheLimb) {
    Editor e = open_sample("biped");
    e.set_view(View::Front);
    const int w = 800, h = 800;
    const glm::vec3 anchor = pos(e, "L_knee_wdg");
    const glm::vec3 s = e.camera.project(anchor, w, h);
    const glm::vec3 moved = drag_position(e.scene.mesh, e.camera, anchor, glm::vec2(s) + glm::vec2(10, -20), w, h, false);
    EXPECT_NEAR(moved.z, anchor.z, 2e-5f);  // front view: the view plane is z = const (float unprojection)
    EXPECT_NEAR(e.camera.project(moved, w, h).x, s.x + 10, 0.01f);
    // Snap: the ray through the knee's pixel enters and leaves the thigh; the widget goes halfway.
    const glm::vec3 snapped = drag_position(e.scene.mesh, e.camera, anchor, glm::vec2(s), w, h, true);
    const Ray ray = e.camera.pixel_ray(s.x, s.y, w, h);
    std::vector<float> hits = ray_hits(e.scene.mesh, ray);
    ASSERT_GE(hits.size(), 2u);
    EXPECT_NEAR(glm::dot(snapped - ray.origin, ray.direction), 0.5f * (hits[0] + hits[1]), 1e-4f);
    EXPECT_LT(snapped.z, ray.origin.z + 1.0f);
    // The sample's leg is about 0.1 m deep; the middle is within it, near its centre line.
    EXPECT_NEAR(snapped.z, 0.0f, 0.05f);
}

TEST(Editor, SaveAsThenSaveAndAutosave) {
    const std::string dir = test::temp_dir();
    setenv("XDG_STATE_HOME", (dir + "/state").c_str(), 1);
    Editor e = open_sample("quadruped");
    EXPECT_FALSE(e.save());  // a new project has no path yet: the app asks (Save As)
    e.set_widget_position(e.scene.project.widgets.find("L_ear1_wdg"), {0.1f, 0.7f, 0.3f});
    EXPECT_TRUE(e.dirty);
    e.autosave();
    const Project autosaved = load_project(Editor::autosave_path());
    EXPECT_EQ(autosaved.widgets.widgets[autosaved.widgets.find("L_ear1_wdg")].position, glm::vec3(0.1f, 0.7f, 0.3f));
    EXPECT_TRUE(e.save_as(dir + "/dog"));  // the extension is added
    EXPECT_FALSE(e.dirty);
    EXPECT_EQ(e.scene.project_path, dir + "/dog.rig.json");
    EXPECT_TRUE(std::filesystem::exists(dir + "/dog.rig.json"));
}

TEST(Editor, OpeningABadFileKeepsTheCurrentScene) {
    Editor e = open_sample("biped");
    const size_t widgets = e.scene.project.widgets.size();
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/bad.glb", "nope");
    EXPECT_FALSE(e.open(dir + "/bad.glb"));
    EXPECT_TRUE(e.status_is_error);
    EXPECT_NE(e.status.find("bad.glb:"), std::string::npos);
    EXPECT_EQ(e.scene.project.widgets.size(), widgets);
    EXPECT_EQ(e.scene.project.template_name, "biped");
}

TEST(Editor, AddPartIsOneUndoStep) {
    Editor e = open_sample("biped");
    const size_t before = e.scene.project.widgets.size();
    e.add_part("tail", "C_hips_wdg", "tail");
    EXPECT_GT(e.scene.project.widgets.size(), before) << e.status;
    e.undo();
    EXPECT_EQ(e.scene.project.widgets.size(), before);
}

TEST(Editor, WeightsInTheBackgroundThenTheMeshFollowsThePose) {
    Editor e = open_sample("biped");
    ASSERT_TRUE(e.build_rig());
    ASSERT_TRUE(e.weights_job != nullptr);  // started by the build, off this thread
    for (int i = 0; i < 6000 && e.weights_job; ++i) {
        e.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(e.weights.has_value()) << e.status;
    EXPECT_EQ(e.weights->vertex_count(), e.scene.mesh.vertex_count());
    // Rest pose: every skinning matrix is the identity.
    for (const glm::mat4& m : e.skin_matrices)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) ASSERT_NEAR(m[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    // Dual quaternions on the CPU: a turned head moves the head's vertices, not the feet's.
    e.dual_quaternion = true;
    e.pose.channels[e.rig->find_control("C_head_ctrl")].rotate = {0.0f, 40.0f, 0.0f};
    e.pose_changed();
    ASSERT_EQ(e.skinned_positions.size(), e.scene.mesh.vertex_count());
    EXPECT_TRUE(e.vertices_changed);
    float head_moved = 0.0f, foot_moved = 0.0f;
    const float h = e.scene.bounds.size().y;
    for (size_t v = 0; v < e.skinned_positions.size(); ++v) {
        const float d = glm::length(e.skinned_positions[v] - e.scene.mesh.positions[v]);
        if (e.scene.mesh.positions[v].y > 0.93f * h) head_moved = std::max(head_moved, d);
        if (e.scene.mesh.positions[v].y < 0.05f * h) foot_moved = std::max(foot_moved, d);
    }
    EXPECT_GT(head_moved, 0.02f * h);
    EXPECT_LT(foot_moved, 1e-5f * h);
}
