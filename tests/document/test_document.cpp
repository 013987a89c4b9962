// The document's commands as the panels and the mouse issue them, with no display: undo/redo,
// saving, autosave, bad files, added parts, the background weights, and the revision counters
// the views key their caches by.
#include "core/document/document.h"
#include "core/project/project.h"
#include "support/test_support.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

using namespace rs;

namespace {
std::unique_ptr<Document> open_sample(const std::string& name) {
    auto d = std::make_unique<Document>();
    EXPECT_TRUE(d->open(bundled_sample(name))) << d->status();
    return d;
}
glm::vec3 pos(const Document& d, const std::string& name) { return d.widgets().widgets[d.widgets().find(name)].position; }
void wait_for_weights(Document& d) {
    for (int i = 0; i < 6000 && d.weights_job(); ++i) {
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}
}  // namespace

TEST(Document, UndoAfterADragRestoresExactPositionsAndRedoReapplies) {
    auto d = open_sample("biped");
    const int knee = d->widgets().find("L_knee_wdg");
    const glm::vec3 before = pos(*d, "L_knee_wdg"), partner_before = pos(*d, "R_knee_wdg");
    d->begin_edit();  // one drag, many moves: one undo step
    for (int i = 1; i <= 10; ++i) d->move_widget(knee, before + glm::vec3(0.01f * i, 0.0f, 0.003f * i));
    d->end_edit();
    const glm::vec3 after = pos(*d, "L_knee_wdg");
    EXPECT_EQ(pos(*d, "R_knee_wdg"), glm::vec3(-after.x, after.y, after.z));
    d->undo();
    EXPECT_EQ(pos(*d, "L_knee_wdg"), before);
    EXPECT_EQ(pos(*d, "R_knee_wdg"), partner_before);
    d->redo();
    EXPECT_EQ(pos(*d, "L_knee_wdg"), after);
    d->undo();
    d->undo();  // nothing more to undo: no change
    EXPECT_EQ(pos(*d, "L_knee_wdg"), before);
}

TEST(Document, SaveAsThenSaveAndAutosave) {
    const std::string dir = test::temp_dir();
    setenv("XDG_STATE_HOME", (dir + "/state").c_str(), 1);
    auto d = open_sample("quadruped");
    EXPECT_FALSE(d->save());  // a new project has no path yet: the app asks (Save As)
    d->set_widget_position(d->widgets().find("L_ear1_wdg"), {0.1f, 0.7f, 0.3f});
    EXPECT_TRUE(d->dirty());
    d->autosave();
    const Project autosaved = load_project(Document::autosave_path());
    EXPECT_EQ(autosaved.widgets.widgets[autosaved.widgets.find("L_ear1_wdg")].position, glm::vec3(0.1f, 0.7f, 0.3f));
    EXPECT_TRUE(d->save_as(dir + "/dog"));  // the extension is added
    EXPECT_FALSE(d->dirty());
    EXPECT_EQ(d->scene().project_path, dir + "/dog.rig.json");
    EXPECT_TRUE(std::filesystem::exists(dir + "/dog.rig.json"));
}

TEST(Document, OpeningABadFileKeepsTheCurrentScene) {
    auto d = open_sample("biped");
    const size_t widgets = d->widgets().size();
    const uint64_t mesh = d->revisions().mesh;
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/bad.glb", "nope");
    EXPECT_FALSE(d->open(dir + "/bad.glb"));
    EXPECT_TRUE(d->status_is_error());
    EXPECT_NE(d->status().find("bad.glb:"), std::string::npos);
    EXPECT_EQ(d->widgets().size(), widgets);
    EXPECT_EQ(d->scene().project.template_name, "biped");
    EXPECT_EQ(d->revisions().mesh, mesh);  // nothing to upload again
}

TEST(Document, AddPartIsOneUndoStep) {
    auto d = open_sample("biped");
    const size_t before = d->widgets().size();
    d->add_part("tail", "C_hips_wdg", "tail");
    EXPECT_GT(d->widgets().size(), before) << d->status();
    d->undo();
    EXPECT_EQ(d->widgets().size(), before);
}

TEST(Document, WeightsInTheBackgroundThenTheMeshFollowsThePose) {
    auto d = open_sample("biped");
    ASSERT_TRUE(d->build_rig());
    ASSERT_TRUE(d->weights_job() != nullptr);  // started by the build, off this thread
    wait_for_weights(*d);
    ASSERT_TRUE(d->weights().has_value()) << d->status();
    EXPECT_EQ(d->weights()->vertex_count(), d->scene().mesh.vertex_count());
    // Rest pose: every skinning matrix is the identity.
    for (const glm::mat4& m : d->skin_matrices())
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) ASSERT_NEAR(m[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    // Dual quaternions on the CPU: a turned head moves the head's vertices, not the feet's.
    d->set_dual_quaternion(true);
    const uint64_t skinned = d->revisions().skinned;
    RigPose turned = d->pose();
    turned.channels[d->rig()->find_control("C_head_ctrl")].rotate = {0.0f, 40.0f, 0.0f};
    d->edit_pose(turned);
    const std::vector<glm::vec3>& skin = d->skinned_positions();
    ASSERT_EQ(skin.size(), d->scene().mesh.vertex_count());
    EXPECT_GT(d->revisions().skinned, skinned);  // the renderer uploads the CPU-skinned mesh
    float head_moved = 0.0f, foot_moved = 0.0f;
    const float h = d->scene().bounds.size().y;
    for (size_t v = 0; v < skin.size(); ++v) {
        const float dist = glm::length(skin[v] - d->scene().mesh.positions[v]);
        if (d->scene().mesh.positions[v].y > 0.93f * h) head_moved = std::max(head_moved, dist);
        if (d->scene().mesh.positions[v].y < 0.05f * h) foot_moved = std::max(foot_moved, dist);
    }
    EXPECT_GT(head_moved, 0.02f * h);
    EXPECT_LT(foot_moved, 1e-5f * h);
}

// What a view caches is redone exactly when the revision of what it shows moves on: the mesh
// on open, the rig on each build, the weights when they arrive, the heat map when its joint,
// the mode or the weights change, the pose on each edit, the CPU skin only when skinning on
// the CPU (or going back to the rest mesh).
TEST(Document, RevisionsMoveOnOnlyWithWhatChanged) {
    auto d = open_sample("quadruped");
    const Revisions opened = d->revisions();
    EXPECT_EQ(opened.mesh, 1u);
    EXPECT_EQ(opened.rig, 0u);
    d->set_widget_position(d->widgets().find("L_ear1_wdg"), {0.1f, 0.7f, 0.3f});
    EXPECT_EQ(d->revisions().mesh, opened.mesh);  // widgets are not the mesh
    ASSERT_TRUE(d->build_rig());
    const Revisions built = d->revisions();
    EXPECT_EQ(built.rig, opened.rig + 1);
    EXPECT_GT(built.heat, opened.heat);
    EXPECT_EQ(built.skinned, opened.skinned);  // GPU skinning: the rest mesh stays uploaded
    wait_for_weights(*d);
    ASSERT_TRUE(d->weights().has_value()) << d->status();
    const Revisions weighted = d->revisions();
    EXPECT_EQ(weighted.weights, built.weights + 1);
    EXPECT_EQ(weighted.heat, built.heat + 1);
    RigPose p = d->pose();
    p.channels[d->rig()->find_control("C_head_ctrl")].rotate = {0.0f, 20.0f, 0.0f};
    d->edit_pose(p);
    EXPECT_EQ(d->revisions().pose, weighted.pose + 1);
    EXPECT_EQ(d->revisions().skinned, weighted.skinned);  // linear blend runs on the GPU
    const int hip = d->rig()->skeleton.find("L_hip_jnt");
    d->show_heat(hip);
    EXPECT_EQ(d->revisions().heat, weighted.heat + 1);
    const std::vector<float> heat = d->heat();
    ASSERT_EQ(heat.size(), d->scene().mesh.vertex_count());
    EXPECT_NEAR(*std::max_element(heat.begin(), heat.end()), 1.0f, 1e-3f);  // some vertex follows the hip alone
    d->edit_widgets();
    EXPECT_TRUE(d->heat().empty());  // no heat map over the widgets
    EXPECT_EQ(d->revisions().heat, weighted.heat + 2);
    d->show_rig();
    EXPECT_EQ(d->heat().size(), d->scene().mesh.vertex_count());
    ASSERT_TRUE(d->build_rig());
    d->stop_weights();
    EXPECT_EQ(d->revisions().rig, built.rig + 1);
    EXPECT_FALSE(d->weights().has_value());  // dropped with the old rig
    EXPECT_EQ(d->revisions().mesh, opened.mesh);
}
