// Posing the document as the viewport, the picker and the channel box drive it, with no
// display: selection, channel edits (one undo step each), reset, pick-walk, matched IK/FK
// switching, the pose library, and a project that reopens posed.
#include "core/document/document.h"
#include "core/project/project.h"
#include "support/pose_compare.h"
#include "support/test_support.h"

#include <filesystem>

using namespace rs;
using rs::test::same_channels;

namespace {

struct Posing {
    Document e;
    explicit Posing(const char* sample) {
        EXPECT_TRUE(e.open(bundled_sample(sample))) << e.status();
        EXPECT_TRUE(e.build_rig()) << e.status();
        e.stop_weights();  // the weights are not needed here
    }
    int control(const char* name) const { return e.rig()->find_control(name); }
    glm::vec3 joint(const char* name) const { return glm::vec3(joint_world(*e.rig(), e.rig_state(), e.rig()->skeleton.find(name))[3]); }
};

}  // namespace

TEST(DocumentPose, ClickShiftAndCtrlSelect) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl"), hand = p.control("L_armIk_ctrl"), head = p.control("C_head_ctrl");
    p.e.select_control(foot);
    p.e.select_control(hand, SelectMode::Add);
    p.e.select_control(head, SelectMode::Add);
    EXPECT_EQ(p.e.control_selection(), (std::vector<int>{foot, hand, head}));
    EXPECT_EQ(p.e.active_control(), head);
    p.e.select_control(hand, SelectMode::Toggle);
    EXPECT_EQ(p.e.control_selection(), (std::vector<int>{foot, head}));
    p.e.select_control(hand, SelectMode::Toggle);
    EXPECT_EQ(p.e.active_control(), hand);
    p.e.select_control(foot);
    EXPECT_EQ(p.e.control_selection(), (std::vector<int>{foot}));
    p.e.select_control(-1);
    EXPECT_TRUE(p.e.control_selection().empty());
    EXPECT_EQ(p.e.active_control(), -1);
}

TEST(DocumentPose, ChannelEditsAreOneUndoStepEach) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl");
    const int roll = p.e.rig()->find_attribute(foot, "footRoll");
    p.e.begin_pose_edit();  // a slider drag: many values, one step
    for (int v = 1; v <= 30; ++v) {
        RigPose next = p.e.pose();
        next.attributes[roll] = float(v);
        p.e.edit_pose(next);
    }
    p.e.end_pose_edit();
    p.e.begin_pose_edit();
    RigPose turned = p.e.pose();
    turned.channels[foot].rotate.x = 12.5f;
    p.e.edit_pose(turned);
    p.e.end_pose_edit();
    p.e.undo();
    EXPECT_EQ(p.e.pose().channels[foot].rotate.x, 0.0f);
    EXPECT_EQ(p.e.pose().attributes[roll], 30.0f);
    p.e.undo();
    EXPECT_EQ(p.e.pose().attributes[roll], p.e.rig()->attributes[roll].default_value);
}

TEST(DocumentPose, ResetSelectedAndResetAll) {
    Posing p("quadruped");
    RigPose posed = p.e.pose();
    for (auto& ch : posed.channels) ch.rotate = {5.0f, 6.0f, 7.0f};
    p.e.set_pose(posed, "test pose");
    const int head = p.control("C_head_ctrl");
    p.e.select_control(head);
    p.e.reset_selected_controls();
    EXPECT_EQ(p.e.pose().channels[head].rotate, glm::vec3(0.0f));
    EXPECT_EQ(p.e.pose().channels[p.control("C_chest_ctrl")].rotate, glm::vec3(5.0f, 6.0f, 7.0f));
    p.e.reset_all_controls();
    EXPECT_TRUE(same_channels(p.e.pose(), rest_pose(*p.e.rig())));
    p.e.undo();
    p.e.undo();
    EXPECT_TRUE(same_channels(p.e.pose(), posed));
}

TEST(DocumentPose, ArrowsPickWalkFromTheActiveControl) {
    Posing p("biped");
    p.e.select_control(p.control("L_shoulderFk_ctrl"));
    p.e.walk(WalkDirection::Down);
    EXPECT_EQ(p.e.rig()->controls[p.e.active_control()].name, "L_elbowFk_ctrl");
    p.e.walk(WalkDirection::Up);
    EXPECT_EQ(p.e.rig()->controls[p.e.active_control()].name, "L_shoulderFk_ctrl");
    p.e.select_control(p.control("L_armIk_ctrl"));
    p.e.walk(WalkDirection::Right);
    EXPECT_EQ(p.e.rig()->controls[p.e.active_control()].name, "R_armIk_ctrl");
    for (int i = 0; i < 40; ++i) p.e.walk(WalkDirection::Up);
    EXPECT_EQ(p.e.rig()->controls[p.e.active_control()].name, "C_root_ctrl");
}

TEST(DocumentPose, IkFkSwitchFromTheDocumentDoesNotMoveTheLimb) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl");
    RigPose posed = p.e.pose();
    posed.channels[foot].translate = glm::vec3(0.05f, 0.15f, 0.1f) * p.e.rig()->height;
    posed.channels[foot].rotate = {20.0f, 10.0f, 0.0f};
    p.e.set_pose(posed, "raise the foot");
    p.e.select_control(foot);
    const char* joints[] = {"L_hip_jnt", "L_knee_jnt", "L_ankle_jnt", "L_ball_jnt"};
    std::vector<glm::vec3> before;
    for (const char* j : joints) before.push_back(p.joint(j));
    const int ikfk = p.e.active_limb()->limb.ikfk;
    const float mode = p.e.pose().attributes[ikfk];
    ASSERT_TRUE(p.e.switch_ikfk());
    EXPECT_NE(p.e.pose().attributes[ikfk], mode);
    for (size_t i = 0; i < before.size(); ++i) EXPECT_LT(glm::length(p.joint(joints[i]) - before[i]), 1e-4f * p.e.rig()->height) << joints[i];
    ASSERT_TRUE(p.e.switch_ikfk());  // and back
    for (size_t i = 0; i < before.size(); ++i) EXPECT_LT(glm::length(p.joint(joints[i]) - before[i]), 1e-4f * p.e.rig()->height) << joints[i];
    p.e.undo();
    EXPECT_NE(p.e.pose().attributes[ikfk], mode);
}

TEST(DocumentPose, LibraryPoseAppliesMirroredAndBlended) {
    Posing p("biped");
    const int shoulder = p.control("L_shoulderFk_ctrl"), partner = p.control("R_shoulderFk_ctrl");
    RigPose wave = p.e.pose();
    wave.channels[shoulder].rotate = {0.0f, 0.0f, 60.0f};
    p.e.set_pose(wave, "wave");
    p.e.add_library_pose("wave", "");
    p.e.add_library_pose("wave", "");  // a second one gets a unique name
    ASSERT_EQ(p.e.scene().project.library.size(), 2u);
    EXPECT_EQ(p.e.scene().project.library[1].name, "wave 2");
    p.e.reset_all_controls();
    p.e.apply_library_pose(0, false, 0.5f);
    EXPECT_NEAR(p.e.pose().channels[shoulder].rotate.z, 30.0f, 1e-3f);
    p.e.reset_all_controls();
    p.e.apply_library_pose(0, true, 1.0f);
    EXPECT_NEAR(p.e.pose().channels[partner].rotate.z, 60.0f, 1e-3f);  // behaviour-mirrored: the same numbers
    EXPECT_NEAR(glm::length(p.e.pose().channels[shoulder].rotate), 0.0f, 1e-3f);
    // The mirrored arm is the mirror image of the original one.
    const glm::vec3 right = p.joint("R_wrist_jnt");
    p.e.apply_library_pose(0, false, 1.0f);
    const glm::vec3 left = p.joint("L_wrist_jnt");
    EXPECT_LT(glm::length(right - glm::vec3(-left.x, left.y, left.z)), 1e-4f * p.e.rig()->height);
}

TEST(DocumentPose, AProjectReopensPosedWithItsLibrary) {
    Posing p("biped");
    const int foot = p.control("L_legIk_ctrl");
    RigPose posed = p.e.pose();
    posed.channels[foot].translate = {0.0f, 0.1f, 0.0f};
    posed.attributes[p.e.rig()->find_attribute(foot, "footRoll")] = 25.0f;
    p.e.set_pose(posed, "pose");
    p.e.add_library_pose("raised", "");
    const glm::vec3 ankle = p.joint("L_ankle_jnt");
    const std::string path = test::temp_dir() + "/posed.rig.json";
    ASSERT_TRUE(p.e.save_as(path)) << p.e.status();
    Document reopened;
    ASSERT_TRUE(reopened.open(path)) << reopened.status();
    reopened.stop_weights();
    ASSERT_TRUE(reopened.rig().has_value());  // rebuilt, posed
    EXPECT_TRUE(reopened.rig_mode());
    EXPECT_EQ(reopened.pose().channels[foot].translate, glm::vec3(0.0f, 0.1f, 0.0f));
    const glm::vec3 again(joint_world(*reopened.rig(), reopened.rig_state(), reopened.rig()->skeleton.find("L_ankle_jnt"))[3]);
    EXPECT_LT(glm::length(again - ankle), 1e-6f);
    ASSERT_EQ(reopened.scene().project.library.size(), 1u);
    EXPECT_EQ(reopened.scene().project.library[0].name, "raised");
    EXPECT_FALSE(reopened.dirty());
}

TEST(DocumentPose, RebuildingKeepsThePoseByName) {
    Posing p("biped");
    const int head = p.control("C_head_ctrl");
    RigPose posed = p.e.pose();
    posed.channels[head].rotate = {0.0f, 30.0f, 0.0f};
    p.e.set_pose(posed, "look");
    ASSERT_TRUE(p.e.build_rig());
    p.e.stop_weights();
    EXPECT_EQ(p.e.pose().channels[p.control("C_head_ctrl")].rotate, glm::vec3(0.0f, 30.0f, 0.0f));
}

// Import... with another character's project: its current pose and library arrive by control
// names, rotations as they are, translations scaled by the characters' heights.
TEST(DocumentPose, ImportingAProjectTransfersItsPoses) {
    RS_REQUIRE_SHARED_ASSET(cesium, "CesiumMan.glb");
    Posing from("biped");
    const int foot = from.control("L_legIk_ctrl"), head = from.control("C_head_ctrl");
    RigPose posed = from.e.pose();
    posed.channels[foot].translate = {0.0f, 0.2f, 0.0f};
    posed.channels[head].rotate = {0.0f, 35.0f, 0.0f};
    from.e.set_pose(posed, "pose");
    from.e.add_library_pose("look", "");
    const std::string path = test::temp_dir() + "/hero.rig.json";
    ASSERT_TRUE(from.e.save_as(path));

    Document to;
    OpenOptions biped;
    biped.template_name = "biped";
    ASSERT_TRUE(to.open(cesium, biped)) << to.status();
    ASSERT_TRUE(to.build_rig());
    to.stop_weights();
    ASSERT_TRUE(to.import_poses(path)) << to.status();
    ASSERT_EQ(to.scene().project.library.size(), 2u);  // the current pose, then the library's
    EXPECT_EQ(to.scene().project.library[0].name, "current (hero)");
    EXPECT_EQ(to.scene().project.library[1].name, "look (hero)");
    const float scale = to.rig()->height / from.e.rig()->height;
    const NamedControlPose& f = to.scene().project.library[1].pose.controls.at("L_legIk_ctrl");
    EXPECT_NEAR(f.translate.y, 0.2f * scale, 1e-6f);
    EXPECT_EQ(to.scene().project.library[1].pose.controls.at("C_head_ctrl").rotate, glm::vec3(0.0f, 35.0f, 0.0f));
    to.apply_library_pose(1, false, 1.0f);
    EXPECT_EQ(to.pose().channels[to.rig()->find_control("C_head_ctrl")].rotate, glm::vec3(0.0f, 35.0f, 0.0f));
    EXPECT_FALSE(to.import_poses(test::temp_dir() + "/missing.json"));  // reported, nothing added
    EXPECT_EQ(to.scene().project.library.size(), 2u);
    EXPECT_TRUE(to.status_is_error());
}

// A library pose applied to the selected controls only: a left-hand curl, mirrored onto the
// selected right hand, leaves everything else as it was.
TEST(DocumentPose, ALibraryPoseCanGoToTheSelectedControlsOnly) {
    Posing p("biped");
    const int hand = p.control("L_hand_ctrl"), right_hand = p.control("R_hand_ctrl"), head = p.control("C_head_ctrl");
    const int curl = p.e.rig()->find_attribute(hand, "curl");
    ASSERT_GE(curl, 0);
    RigPose fist = p.e.pose();
    fist.attributes[curl] = 80.0f;
    fist.channels[head].rotate = {0.0f, 20.0f, 0.0f};
    p.e.set_pose(fist, "fist");
    p.e.add_library_pose("fist", "");
    p.e.reset_all_controls();
    p.e.select_control(right_hand);
    p.e.apply_library_pose(0, true, 1.0f, true);
    EXPECT_EQ(p.e.pose().attributes[p.e.rig()->find_attribute(right_hand, "curl")], 80.0f);
    EXPECT_EQ(p.e.pose().attributes[curl], 0.0f);  // the left hand is not selected
    EXPECT_EQ(p.e.pose().channels[head].rotate, glm::vec3(0.0f));
    p.e.select_control(-1);
    p.e.apply_library_pose(0, false, 1.0f, true);  // nothing selected: nothing happens, and it says so
    EXPECT_TRUE(p.e.status_is_error());
    EXPECT_EQ(p.e.pose().attributes[curl], 0.0f);
}
