// Posing in the editor as the viewport, the picker and the channel box drive it: selection,
// manipulator drags (exact undo, one step per drag), pick-walk, matched IK/FK switching, the
// pose library, and a project that reopens posed.
#include "core/project/project.h"
#include "render/rig_drawing.h"
#include "support/test_support.h"
#include "ui/control_picking.h"
#include "ui/editor.h"
#include "ui/manipulator.h"
#include "ui/picker_layout.h"

#include <filesystem>

using namespace rs;

namespace {

constexpr int kW = 1200, kH = 800;

struct Posing {
    Editor e;
    explicit Posing(const char* sample) {
        EXPECT_TRUE(e.open(bundled_sample(sample))) << e.status;
        EXPECT_TRUE(e.build_rig()) << e.status;
        e.weights_job.reset();  // the weights are not needed here
    }
    int control(const char* name) const { return e.rig->find_control(name); }
    glm::vec3 joint(const char* name) const { return glm::vec3(joint_world(*e.rig, e.rig_state, e.rig->skeleton.find(name))[3]); }
    glm::vec3 control_position(int c) const { return glm::vec3(e.rig_state.world[e.rig->controls[c].node][3]); }
    glm::vec2 screen(const glm::vec3& p) const { return glm::vec2(e.camera.project(p, kW, kH)); }
};

bool same_channels(const RigPose& a, const RigPose& b) {
    for (size_t c = 0; c < a.channels.size(); ++c)
        if (a.channels[c].translate != b.channels[c].translate || a.channels[c].rotate != b.channels[c].rotate) return false;
    return a.attributes == b.attributes;
}

}  // namespace

TEST(EditorPose, ClickShiftAndCtrlSelect) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl"), hand = p.control("L_armIk_ctrl"), head = p.control("C_head_ctrl");
    p.e.select_control(foot);
    p.e.select_control(hand, SelectMode::Add);
    p.e.select_control(head, SelectMode::Add);
    EXPECT_EQ(p.e.control_selection, (std::vector<int>{foot, hand, head}));
    EXPECT_EQ(p.e.selected_control, head);
    p.e.select_control(hand, SelectMode::Toggle);
    EXPECT_EQ(p.e.control_selection, (std::vector<int>{foot, head}));
    p.e.select_control(hand, SelectMode::Toggle);
    EXPECT_EQ(p.e.selected_control, hand);
    p.e.select_control(foot);
    EXPECT_EQ(p.e.control_selection, (std::vector<int>{foot}));
    p.e.select_control(-1);
    EXPECT_TRUE(p.e.control_selection.empty());
    EXPECT_EQ(p.e.selected_control, -1);
}

TEST(EditorPose, ClickingAControlCurvePicksIt) {
    Posing p("biped");
    p.e.camera.set_view(View::Front);
    p.e.camera.frame(p.e.scene.bounds);
    int exact = 0;
    for (const char* name : {"L_legIk_ctrl", "R_armIk_ctrl", "C_chest_ctrl", "L_shoulderFk_ctrl", "C_head_ctrl"}) {
        const int c = p.control(name);
        std::vector<glm::vec3> segments;
        // A point on the curve, a quarter of the way along its first segment.
        const glm::mat4& w = p.e.rig_state.world[p.e.rig->controls[c].node];
        control_curve_segments(p.e.rig->controls[c], w, segments);
        ASSERT_GE(segments.size(), 2u);
        const glm::vec2 at = p.screen(glm::mix(segments[0], segments[1], 0.25f));
        const int picked = pick_control(*p.e.rig, p.e.rig_state, p.e.camera, at, kW, kH);
        EXPECT_GE(picked, 0) << name;
        exact += picked == c;
    }
    EXPECT_GE(exact, 4);
    EXPECT_EQ(pick_control(*p.e.rig, p.e.rig_state, p.e.camera, {2.0f, 2.0f}, kW, kH), -1);  // a corner: nothing
}

TEST(EditorPose, TranslateDragMovesTheFootAndOneUndoRestoresIt) {
    Posing p("biped");
    p.e.camera.set_view(View::Front);
    p.e.camera.frame(p.e.scene.bounds);
    const int foot = p.control("L_legIk_ctrl");
    p.e.select_control(foot);
    Manipulator m;
    m.mode = ManipulatorMode::Translate;
    m.space = ManipulatorSpace::World;
    const RigPose before = p.e.pose;
    const glm::vec3 ankle = p.joint("L_ankle_jnt");
    // Grab the world-Y arrow 70% along its shaft and drag 60 pixels up in 6 moves.
    const auto handles = m.handles(p.e, p.e.camera, kH);
    ASSERT_EQ(handles.size(), 4u);
    const glm::vec2 grab = p.screen(glm::mix(handles[1].segments[0], handles[1].segments[1], 0.7f));
    ASSERT_TRUE(m.begin_drag(p.e, p.e.camera, grab, kW, kH));
    for (int i = 1; i <= 6; ++i) m.drag(p.e, p.e.camera, grab - glm::vec2(0.0f, 10.0f * i), kW, kH);
    m.end_drag(p.e);
    const float up = 60.0f * p.e.camera.pixel_size_at(p.control_position(foot), kH);
    const glm::vec3 moved = p.joint("L_ankle_jnt") - ankle;
    EXPECT_NEAR(moved.y, up, 0.02f * up);  // straight up by the dragged distance
    EXPECT_LT(std::fabs(moved.x) + std::fabs(moved.z), 1e-3f * up);
    EXPECT_GT(glm::length(p.e.pose.channels[foot].translate), 0.9f * up);
    p.e.undo();  // the whole drag is one step, restored exactly
    EXPECT_TRUE(same_channels(p.e.pose, before));
    EXPECT_LT(glm::length(p.joint("L_ankle_jnt") - ankle), 1e-6f);
    p.e.redo();
    EXPECT_NEAR(p.joint("L_ankle_jnt").y - ankle.y, up, 0.02f * up);
}

TEST(EditorPose, RotateDragTurnsAboutTheAxisFacingTheCamera) {
    Posing p("biped");
    p.e.camera.set_view(View::Front);
    p.e.camera.frame(p.e.scene.bounds);
    const int shoulder = p.control("L_shoulderFk_ctrl");
    p.e.select_control(shoulder);
    Manipulator m;
    m.mode = ManipulatorMode::Rotate;
    m.space = ManipulatorSpace::World;
    const glm::vec3 wrist = p.joint("L_wrist_jnt"), origin = p.control_position(shoulder);
    // The world-Z ring faces the front camera: drag a quarter of the way around it.
    const auto handles = m.handles(p.e, p.e.camera, kH);
    const glm::vec2 c = p.screen(origin);
    const float r = glm::length(p.screen(handles[2].segments[0]) - c);
    ASSERT_TRUE(m.begin_drag(p.e, p.e.camera, c + glm::vec2(r, 0.0f), kW, kH));  // 3 o'clock
    for (int i = 1; i <= 9; ++i) {  // counter-clockwise on screen, to 12 o'clock: +90 about +Z
        const float a = glm::radians(10.0f * i);
        m.drag(p.e, p.e.camera, c + r * glm::vec2(std::cos(a), -std::sin(a)), kW, kH);
    }
    m.end_drag(p.e);
    const glm::vec3 was = wrist - origin, now = p.joint("L_wrist_jnt") - origin;
    // +90 degrees about +Z takes the arm from pointing along +X to pointing up.
    const glm::vec3 expected = glm::vec3(-was.y, was.x, was.z);
    EXPECT_LT(glm::length(now - expected), 0.01f * glm::length(was));
}

TEST(EditorPose, ChannelEditsAreOneUndoStepEach) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl");
    const int roll = p.e.rig->find_attribute(foot, "footRoll");
    p.e.begin_pose_edit();  // a slider drag: many values, one step
    for (int v = 1; v <= 30; ++v) {
        p.e.pose.attributes[roll] = float(v);
        p.e.pose_changed();
    }
    p.e.end_pose_edit();
    p.e.begin_pose_edit();
    p.e.pose.channels[foot].rotate.x = 12.5f;
    p.e.end_pose_edit();
    p.e.undo();
    EXPECT_EQ(p.e.pose.channels[foot].rotate.x, 0.0f);
    EXPECT_EQ(p.e.pose.attributes[roll], 30.0f);
    p.e.undo();
    EXPECT_EQ(p.e.pose.attributes[roll], p.e.rig->attributes[roll].default_value);
}

TEST(EditorPose, ResetSelectedAndResetAll) {
    Posing p("quadruped");
    RigPose posed = p.e.pose;
    for (auto& ch : posed.channels) ch.rotate = {5.0f, 6.0f, 7.0f};
    p.e.set_pose(posed, "test pose");
    const int head = p.control("C_head_ctrl");
    p.e.select_control(head);
    p.e.reset_selected_controls();
    EXPECT_EQ(p.e.pose.channels[head].rotate, glm::vec3(0.0f));
    EXPECT_EQ(p.e.pose.channels[p.control("C_chest_ctrl")].rotate, glm::vec3(5.0f, 6.0f, 7.0f));
    p.e.reset_all_controls();
    EXPECT_TRUE(same_channels(p.e.pose, rest_pose(*p.e.rig)));
    p.e.undo();
    p.e.undo();
    EXPECT_TRUE(same_channels(p.e.pose, posed));
}

TEST(EditorPose, ArrowsPickWalkFromTheActiveControl) {
    Posing p("biped");
    p.e.select_control(p.control("L_shoulderFk_ctrl"));
    p.e.walk(WalkDirection::Down);
    EXPECT_EQ(p.e.rig->controls[p.e.selected_control].name, "L_elbowFk_ctrl");
    p.e.walk(WalkDirection::Up);
    EXPECT_EQ(p.e.rig->controls[p.e.selected_control].name, "L_shoulderFk_ctrl");
    p.e.select_control(p.control("L_armIk_ctrl"));
    p.e.walk(WalkDirection::Right);
    EXPECT_EQ(p.e.rig->controls[p.e.selected_control].name, "R_armIk_ctrl");
    for (int i = 0; i < 40; ++i) p.e.walk(WalkDirection::Up);
    EXPECT_EQ(p.e.rig->controls[p.e.selected_control].name, "C_root_ctrl");
}

TEST(EditorPose, IkFkSwitchFromTheEditorDoesNotMoveTheLimb) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl");
    RigPose posed = p.e.pose;
    posed.channels[foot].translate = glm::vec3(0.05f, 0.15f, 0.1f) * p.e.rig->height;
    posed.channels[foot].rotate = {20.0f, 10.0f, 0.0f};
    p.e.set_pose(posed, "raise the foot");
    p.e.select_control(foot);
    const char* joints[] = {"L_hip_jnt", "L_knee_jnt", "L_ankle_jnt", "L_ball_jnt"};
    std::vector<glm::vec3> before;
    for (const char* j : joints) before.push_back(p.joint(j));
    const int ikfk = p.e.active_limb()->limb.ikfk;
    const float mode = p.e.pose.attributes[ikfk];
    ASSERT_TRUE(p.e.switch_ikfk());
    EXPECT_NE(p.e.pose.attributes[ikfk], mode);
    for (size_t i = 0; i < before.size(); ++i) EXPECT_LT(glm::length(p.joint(joints[i]) - before[i]), 1e-4f * p.e.rig->height) << joints[i];
    ASSERT_TRUE(p.e.switch_ikfk());  // and back
    for (size_t i = 0; i < before.size(); ++i) EXPECT_LT(glm::length(p.joint(joints[i]) - before[i]), 1e-4f * p.e.rig->height) << joints[i];
    p.e.undo();
    EXPECT_NE(p.e.pose.attributes[ikfk], mode);
}

TEST(EditorPose, LibraryPoseAppliesMirroredAndBlended) {
    Posing p("biped");
    const int shoulder = p.control("L_shoulderFk_ctrl"), partner = p.control("R_shoulderFk_ctrl");
    RigPose wave = p.e.pose;
    wave.channels[shoulder].rotate = {0.0f, 0.0f, 60.0f};
    p.e.set_pose(wave, "wave");
    p.e.add_library_pose("wave", "");
    p.e.add_library_pose("wave", "");  // a second one gets a unique name
    ASSERT_EQ(p.e.scene.project.library.size(), 2u);
    EXPECT_EQ(p.e.scene.project.library[1].name, "wave 2");
    p.e.reset_all_controls();
    p.e.apply_library_pose(0, false, 0.5f);
    EXPECT_NEAR(p.e.pose.channels[shoulder].rotate.z, 30.0f, 1e-3f);
    p.e.reset_all_controls();
    p.e.apply_library_pose(0, true, 1.0f);
    EXPECT_NEAR(p.e.pose.channels[partner].rotate.z, 60.0f, 1e-3f);  // behaviour-mirrored: the same numbers
    EXPECT_NEAR(glm::length(p.e.pose.channels[shoulder].rotate), 0.0f, 1e-3f);
    // The mirrored arm is the mirror image of the original one.
    const glm::vec3 right = p.joint("R_wrist_jnt");
    p.e.apply_library_pose(0, false, 1.0f);
    const glm::vec3 left = p.joint("L_wrist_jnt");
    EXPECT_LT(glm::length(right - glm::vec3(-left.x, left.y, left.z)), 1e-4f * p.e.rig->height);
}

TEST(EditorPose, AProjectReopensPosedWithItsLibrary) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl");
    RigPose posed = p.e.pose;
    posed.channels[foot].translate = {0.0f, 0.1f, 0.0f};
    posed.attributes[p.e.rig->find_attribute(foot, "footRoll")] = 25.0f;
    p.e.set_pose(posed, "pose");
    p.e.add_library_pose("raised", "");
    const glm::vec3 ankle = p.joint("L_ankle_jnt");
    const std::string path = test::temp_dir() + "/posed.rig.json";
    ASSERT_TRUE(p.e.save_as(path)) << p.e.status;
    Editor reopened;
    ASSERT_TRUE(reopened.open(path)) << reopened.status;
    reopened.weights_job.reset();
    ASSERT_TRUE(reopened.rig.has_value());  // rebuilt, posed
    EXPECT_TRUE(reopened.rig_mode);
    EXPECT_EQ(reopened.pose.channels[foot].translate, glm::vec3(0.0f, 0.1f, 0.0f));
    const glm::vec3 again(joint_world(*reopened.rig, reopened.rig_state, reopened.rig->skeleton.find("L_ankle_jnt"))[3]);
    EXPECT_LT(glm::length(again - ankle), 1e-6f);
    ASSERT_EQ(reopened.scene.project.library.size(), 1u);
    EXPECT_EQ(reopened.scene.project.library[0].name, "raised");
    EXPECT_FALSE(reopened.dirty);
}

TEST(EditorPose, RebuildingKeepsThePoseByName) {
    Posing p("biped");
    const int head = p.control("C_head_ctrl");
    RigPose posed = p.e.pose;
    posed.channels[head].rotate = {0.0f, 30.0f, 0.0f};
    p.e.set_pose(posed, "look");
    ASSERT_TRUE(p.e.build_rig());
    p.e.weights_job.reset();
    EXPECT_EQ(p.e.pose.channels[p.control("C_head_ctrl")].rotate, glm::vec3(0.0f, 30.0f, 0.0f));
}

TEST(PickerLayout, EveryControlHasItsOwnButtonLaidOutByAnatomy) {
    for (const char* sample : {"biped", "quadruped"}) {
        Posing p(sample);
        const PickerLayout layout = make_picker_layout(*p.e.rig);
        ASSERT_EQ(layout.buttons.size(), p.e.rig->controls.size());
        for (size_t i = 0; i < layout.buttons.size(); ++i) {
            const PickerButton& a = layout.buttons[i];
            EXPECT_EQ(picker_hit(layout, a.center), a.control) << sample << " " << p.e.rig->controls[a.control].name;
            EXPECT_GE(a.center.x - a.radius, -1e-3f);
            EXPECT_LE(a.center.x + a.radius, layout.canvas.x + 1e-3f);
            for (size_t j = i + 1; j < layout.buttons.size(); ++j)
                EXPECT_GE(glm::length(a.center - layout.buttons[j].center), a.radius + layout.buttons[j].radius - 0.5f)
                    << p.e.rig->controls[a.control].name << " / " << p.e.rig->controls[layout.buttons[j].control].name;
        }
        auto at = [&](const char* name) { return layout.buttons[p.control(name)].center; };
        if (std::string(sample) == "biped") {  // the front view: its left on the right, the head on top
            EXPECT_GT(at("L_armIk_ctrl").x, at("C_chest_ctrl").x);
            EXPECT_LT(at("R_armIk_ctrl").x, at("C_chest_ctrl").x);
            EXPECT_LT(at("C_head_ctrl").y, at("C_chest_ctrl").y);
            EXPECT_LT(at("C_chest_ctrl").y, at("L_legIk_ctrl").y);
            EXPECT_GT(at("L_index1_ctrl").y, 250.0f);  // in the hand inset below the body
        } else {  // the side view: the head to the right of the tail
            EXPECT_GT(at("C_head_ctrl").x, at("C_tail1_ctrl").x);
            EXPECT_LT(at("C_head_ctrl").y, at("L_frontLegIk_ctrl").y);
        }
    }
}

// Import... with another character's project: its current pose and library arrive by control
// names, rotations as they are, translations scaled by the characters' heights.
TEST(EditorPose, ImportingAProjectTransfersItsPoses) {
    RS_REQUIRE_SHARED_ASSET(cesium, "CesiumMan.glb");
    Posing from("biped");
    const int foot = from.control("L_legIk_ctrl"), head = from.control("C_head_ctrl");
    RigPose posed = from.e.pose;
    posed.channels[foot].translate = {0.0f, 0.2f, 0.0f};
    posed.channels[head].rotate = {0.0f, 35.0f, 0.0f};
    from.e.set_pose(posed, "pose");
    from.e.add_library_pose("look", "");
    const std::string path = test::temp_dir() + "/hero.rig.json";
    ASSERT_TRUE(from.e.save_as(path));

    Editor to;
    OpenOptions biped;
    biped.template_name = "biped";
    ASSERT_TRUE(to.open(cesium, biped)) << to.status;
    ASSERT_TRUE(to.build_rig());
    to.weights_job.reset();
    ASSERT_TRUE(to.import_poses(path)) << to.status;
    ASSERT_EQ(to.scene.project.library.size(), 2u);  // the current pose, then the library's
    EXPECT_EQ(to.scene.project.library[0].name, "current (hero)");
    EXPECT_EQ(to.scene.project.library[1].name, "look (hero)");
    const float scale = to.rig->height / from.e.rig->height;
    const NamedControlPose& f = to.scene.project.library[1].pose.controls.at("L_legIk_ctrl");
    EXPECT_NEAR(f.translate.y, 0.2f * scale, 1e-6f);
    EXPECT_EQ(to.scene.project.library[1].pose.controls.at("C_head_ctrl").rotate, glm::vec3(0.0f, 35.0f, 0.0f));
    to.apply_library_pose(1, false, 1.0f);
    EXPECT_EQ(to.pose.channels[to.rig->find_control("C_head_ctrl")].rotate, glm::vec3(0.0f, 35.0f, 0.0f));
    EXPECT_FALSE(to.import_poses(test::temp_dir() + "/missing.json"));  // reported, nothing added
    EXPECT_EQ(to.scene.project.library.size(), 2u);
    EXPECT_TRUE(to.status_is_error);
}

// A library pose applied to the selected controls only: a left-hand curl, mirrored onto the
// selected right hand, leaves everything else as it was.
TEST(EditorPose, ALibraryPoseCanGoToTheSelectedControlsOnly) {
    Posing p("biped");
    const int hand = p.control("L_hand_ctrl"), right_hand = p.control("R_hand_ctrl"), head = p.control("C_head_ctrl");
    const int curl = p.e.rig->find_attribute(hand, "curl");
    ASSERT_GE(curl, 0);
    RigPose fist = p.e.pose;
    fist.attributes[curl] = 80.0f;
    fist.channels[head].rotate = {0.0f, 20.0f, 0.0f};
    p.e.set_pose(fist, "fist");
    p.e.add_library_pose("fist", "");
    p.e.reset_all_controls();
    p.e.select_control(right_hand);
    p.e.apply_library_pose(0, true, 1.0f, true);
    EXPECT_EQ(p.e.pose.attributes[p.e.rig->find_attribute(right_hand, "curl")], 80.0f);
    EXPECT_EQ(p.e.pose.attributes[curl], 0.0f);  // the left hand is not selected
    EXPECT_EQ(p.e.pose.channels[head].rotate, glm::vec3(0.0f));
    p.e.select_control(-1);
    p.e.apply_library_pose(0, false, 1.0f, true);  // nothing selected: nothing happens, and it says so
    EXPECT_TRUE(p.e.status_is_error);
    EXPECT_EQ(p.e.pose.attributes[curl], 0.0f);
}
