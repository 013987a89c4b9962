// The teaching view's switches in the document (issue #14): the shown state loses the switched
// mechanism, and neither the saved project nor the export changes by a byte.
#include "core/document/document.h"
#include "core/document/document_export.h"
#include "support/test_support.h"

using namespace rs;

TEST(DocumentTeach, SwitchesChangeTheShownPoseButNeverTheSaveOrTheExport) {
    Document d;
    ASSERT_TRUE(d.open(bundled_sample("biped"))) << d.status();
    ASSERT_TRUE(d.build_rig());
    d.stop_weights();
    const Rig& rig = *d.rig();
    RigPose posed = d.pose();
    const int arm = rig.find_control("L_armSettings_ctrl");
    posed.attributes[size_t(rig.find_attribute(arm, "ikFk"))] = 100.0f;
    posed.attributes[size_t(rig.find_attribute(arm, "stretch"))] = 1.0f;
    posed.channels[size_t(rig.find_control("L_armIk_ctrl"))].translate = glm::vec3(0.45f, 0.0f, 0.0f) * rig.height;
    posed.attributes[size_t(rig.find_attribute(rig.find_control("L_legIk_ctrl"), "footRoll"))] = 35.0f;
    d.edit_pose(posed);
    const std::string dir = test::temp_dir();
    ASSERT_TRUE(d.save_as(dir + "/teach.rig.json"));
    ExportChoices choices;
    choices.path = dir + "/teach.glb";
    ASSERT_TRUE(export_document(d, choices)) << d.status();
    const std::string saved_on = test::read_file(dir + "/teach.rig.json"), exported_on = test::read_file(choices.path);

    const int elbow = rig.skeleton.find("L_elbow_jnt"), shoulder = rig.skeleton.find("L_shoulder_jnt");
    const auto upper = [&] {
        return glm::length(glm::vec3(joint_world(rig, d.rig_state(), elbow)[3] - joint_world(rig, d.rig_state(), shoulder)[3]));
    };
    const float stretched = upper();
    const uint64_t pose_revision = d.revisions().pose;
    TeachSwitches off;
    off.pole = off.stretch = off.twist = off.foot_roll = off.spline = false;
    d.set_teach_switches(off);
    EXPECT_GT(d.revisions().pose, pose_revision);  // the views redraw the shown state
    const float rest = glm::length(rig.skeleton.joints[size_t(elbow)].position() - rig.skeleton.joints[size_t(shoulder)].position());
    EXPECT_GT(stretched, rest * 1.05f);
    EXPECT_NEAR(upper(), rest, 1e-5f * rig.height);  // shown without stretch
    EXPECT_FALSE(d.dirty());                         // nothing to save

    ASSERT_TRUE(d.save_as(dir + "/teach.rig.json"));
    ASSERT_TRUE(export_document(d, choices)) << d.status();
    EXPECT_GT(saved_on.size(), 1000u);
    EXPECT_EQ(test::read_file(dir + "/teach.rig.json"), saved_on) << "a switched-off mechanism reached the project";
    EXPECT_GT(exported_on.size(), 10000u);
    EXPECT_EQ(test::read_file(choices.path), exported_on) << "a switched-off mechanism reached the export";
    d.set_teach_switches(TeachSwitches{});
    EXPECT_NEAR(upper(), stretched, 1e-6f * rig.height);
}
