// IK/FK clarity (issue #17, item 3): the defaults (arms FK, legs IK), which controls are the
// inactive side of their limb, and grabbing one switching the limb, matched (no joint moves),
// as one undo step reported in the status bar; after the switch the grabbed control works.
#include "core/document/document.h"
#include "core/document/ikfk_grab.h"
#include "core/pose/control_space.h"
#include "core/rig/evaluate.h"
#include "support/test_support.h"

using namespace rs;

namespace {

struct Rigged {
    Document doc;
    explicit Rigged(const char* sample) {
        EXPECT_TRUE(doc.open(bundled_sample(sample))) << doc.status();
        EXPECT_TRUE(doc.build_rig()) << doc.status();
        doc.stop_weights();
    }
    const Rig& rig() const { return *doc.rig(); }
    const RigModule& module(const char* name) const {
        for (const RigModule& m : rig().modules)
            if (m.name == name) return m;
        throw std::runtime_error(std::string("no module ") + name);
    }
    std::vector<glm::vec3> joints() const {
        std::vector<glm::vec3> out;
        for (size_t j = 0; j < rig().skeleton.joints.size(); ++j) out.push_back(glm::vec3(joint_world(rig(), doc.rig_state(), int(j))[3]));
        return out;
    }
};

float max_move(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    float m = 0.0f;
    for (size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::length(a[i] - b[i]));
    return m;
}

}  // namespace

TEST(IkFkGrab, ArmsStartInFkLegsInIk) {
    Rigged b("biped");
    for (const char* arm : {"L_arm", "R_arm"}) EXPECT_EQ(limb_mode(b.doc.pose(), b.module(arm)), LimbMode::Fk) << arm;
    for (const char* leg : {"L_leg", "R_leg"}) EXPECT_EQ(limb_mode(b.doc.pose(), b.module(leg)), LimbMode::Ik) << leg;
    Rigged q("quadruped");
    for (const char* leg : {"L_frontLeg", "R_frontLeg", "L_hindLeg", "R_hindLeg"})
        EXPECT_EQ(limb_mode(q.doc.pose(), q.module(leg)), LimbMode::Ik) << leg;
}

TEST(IkFkGrab, TheInactiveSideIsTheOtherModesControls) {
    Rigged b("biped");
    const std::vector<bool> inactive = inactive_controls(b.rig(), b.doc.pose());
    const RigModule& arm = b.module("L_arm");
    const RigModule& leg = b.module("L_leg");
    EXPECT_TRUE(inactive[arm.limb.ik_control]);
    EXPECT_TRUE(inactive[arm.limb.pole_control]);
    EXPECT_FALSE(inactive[leg.limb.ik_control]);
    EXPECT_FALSE(inactive[leg.limb.settings_control]);  // the switches are always at hand
    int fk = 0;
    for (int c : arm.limb.fk_controls) {
        if (c < 0) continue;
        EXPECT_FALSE(inactive[c]) << b.rig().controls[c].name;
        ++fk;
    }
    int leg_fk = 0;
    for (int c : leg.limb.fk_controls) {
        if (c < 0) continue;
        EXPECT_TRUE(inactive[c]) << b.rig().controls[c].name;
        ++leg_fk;
    }
    EXPECT_EQ(leg_fk, 4);  // hip, knee, ankle, ball
    EXPECT_EQ(fk, 3);  // shoulder, elbow, wrist
    EXPECT_FALSE(inactive[b.rig().find_control("C_chest_ctrl")]);
    int count = 0;
    for (size_t c = 0; c < inactive.size(); ++c) {
        count += inactive[c];
        EXPECT_EQ(inactive[c], control_inactive(b.rig(), b.doc.pose(), int(c))) << b.rig().controls[c].name;
    }
    EXPECT_EQ(count, 2 * 2 + 2 * leg_fk);  // both arms' IK and pole, both legs' FK chain
}

TEST(IkFkGrab, GrabbingTheArmsIkControlSwitchesItMatchedAndItThenMovesTheWrist) {
    Rigged b("biped");
    const RigModule& arm = b.module("L_arm");
    const int ik = arm.limb.ik_control;
    const std::vector<glm::vec3> before = b.joints();
    const RigPose fk_pose = b.doc.pose();
    EXPECT_TRUE(b.doc.grab_control(ik));
    EXPECT_EQ(b.doc.active_control(), ik);
    EXPECT_EQ(limb_mode(b.doc.pose(), arm), LimbMode::Ik);
    EXPECT_LT(max_move(before, b.joints()), 1e-4f * b.rig().height);  // matched: nothing moved
    EXPECT_NE(b.doc.status().find("L_arm switched to IK (matched)"), std::string::npos) << b.doc.status();
    EXPECT_FALSE(control_inactive(b.rig(), b.doc.pose(), ik));
    EXPECT_TRUE(control_inactive(b.rig(), b.doc.pose(), arm.limb.fk_controls[0]));

    // Now the IK control does something: 5 cm in and 5 cm up (within reach) takes the wrist there.
    const int wrist = arm.limb.joints[2];
    const glm::vec3 w0 = b.joints()[wrist], move(-0.05f, 0.05f, 0.0f);
    RigPose up = b.doc.pose();
    const glm::quat space = control_space_rotation(b.rig(), b.doc.pose(), b.doc.rig_state(), ik);
    up.channels[ik].translate = translate_by(space, up.channels[ik].translate, move);
    b.doc.set_pose(up, "up");
    EXPECT_LT(glm::length(b.joints()[wrist] - (w0 + move)), 1e-3f);

    // Grabbing an FK control switches back; a grab of an active control switches nothing.
    EXPECT_TRUE(b.doc.grab_control(arm.limb.fk_controls[0]));
    EXPECT_EQ(limb_mode(b.doc.pose(), arm), LimbMode::Fk);
    EXPECT_FALSE(b.doc.grab_control(arm.limb.fk_controls[1]));
    EXPECT_FALSE(b.doc.grab_control(b.rig().find_control("C_chest_ctrl")));
    EXPECT_EQ(limb_mode(b.doc.pose(), arm), LimbMode::Fk);

    // Each switch is one undo step: two undos take the lift back, a third the first switch.
    b.doc.undo();
    EXPECT_EQ(limb_mode(b.doc.pose(), arm), LimbMode::Ik);
    b.doc.undo();
    b.doc.undo();
    EXPECT_EQ(limb_mode(b.doc.pose(), arm), LimbMode::Fk);
    EXPECT_LT(max_move(before, b.joints()), 1e-6f);
}

TEST(IkFkGrab, AddingToTheSelectionAlsoSwitches) {
    Rigged b("biped");
    const RigModule& leg = b.module("R_leg");
    b.doc.select_control(b.rig().find_control("C_chest_ctrl"));
    EXPECT_TRUE(b.doc.grab_control(leg.limb.fk_controls[0], SelectMode::Add));
    EXPECT_EQ(b.doc.control_selection().size(), 2u);
    EXPECT_EQ(limb_mode(b.doc.pose(), leg), LimbMode::Fk);
}
