// Keys from other commands (issue #15): a saved pose applied as keys at the current frame (also
// mirrored, and plain Apply with auto-key on), and the IK/FK switch keyed with matching at a
// frame: the switch stepped, the limb's new controls keyed, and the state before it held on the
// frame before, so the deform joints do not pop on either frame.
#include "core/anim/sample_clip.h"
#include "core/document/document.h"
#include "core/document/ikfk_grab.h"
#include "core/rig/evaluate.h"
#include "support/test_support.h"
#include "support/document_support.h"

#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>

using namespace rs;

namespace {

int control(const Document& d, const std::string& name) {
    const int c = d.rig()->find_control(name);
    EXPECT_GE(c, 0) << name;
    return c;
}

const RigModule& module(const Document& d, const std::string& name) {
    for (const RigModule& m : d.rig()->modules)
        if (m.name == name) return m;
    throw std::runtime_error("no module " + name);
}

std::vector<glm::vec3> deform_joints(const Document& d) {
    std::vector<glm::vec3> out;
    for (size_t j = 0; j < d.rig()->skeleton.joints.size(); ++j)
        out.push_back(glm::vec3(joint_world(*d.rig(), d.rig_state(), int(j))[3]));
    return out;
}

float max_move(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    float m = 0.0f;
    for (size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::length(a[i] - b[i]));
    return m;
}

const AnimCurve* curve(const Clip& clip, const std::string& control, int channel) {
    const auto it = clip.controls.find(control);
    return it == clip.controls.end() ? nullptr : &it->second.channels[channel];
}

const AnimCurve* attribute(const Clip& clip, const std::string& control, const std::string& name) {
    const auto it = clip.controls.find(control);
    if (it == clip.controls.end()) return nullptr;
    const auto a = it->second.attributes.find(name);
    return a == it->second.attributes.end() ? nullptr : &a->second;
}

// A library pose "lift": the left foot up 0.2, the left shoulder turned 30 degrees about Z.
void save_lift_pose(Document& d) {
    RigPose p = d.pose();
    p.channels[control(d, "L_legIk_ctrl")].translate.y = 0.2f;
    p.channels[control(d, "L_shoulderFk_ctrl")].rotate.z = 30.0f;
    d.set_pose(p, "lift");
    d.add_library_pose("lift", "");
    d.reset_all_controls();
}

}  // namespace

TEST(DocumentPoseKeys, ApplyAsKeyKeysThePosesControlsAtTheFrameAsOneStep) {
    auto d = test::rigged_sample();
    save_lift_pose(*d);
    const int foot = control(*d, "L_legIk_ctrl");
    d->set_frame(10.0f);
    d->apply_library_pose_as_key(0, false);
    ASSERT_NE(d->clip(), nullptr);
    // An empty clip: exactly the two controls the pose names, keyed on frame 10 with its values.
    EXPECT_EQ(d->clip()->controls.size(), 2u);
    ASSERT_NE(curve(*d->clip(), "L_legIk_ctrl", 1), nullptr);
    ASSERT_NE(curve(*d->clip(), "L_legIk_ctrl", 1)->key_at(10.0f), nullptr);
    EXPECT_FLOAT_EQ(curve(*d->clip(), "L_legIk_ctrl", 1)->key_at(10.0f)->value, 0.2f);
    ASSERT_NE(curve(*d->clip(), "L_shoulderFk_ctrl", 5)->key_at(10.0f), nullptr);
    EXPECT_FLOAT_EQ(curve(*d->clip(), "L_shoulderFk_ctrl", 5)->key_at(10.0f)->value, 30.0f);
    EXPECT_FLOAT_EQ(d->pose().channels[foot].translate.y, 0.2f);

    // Rest keyed on frame 1 first (undo the apply, key all, apply again): the foot then rises
    // from 0 on frame 1 to 0.2 on frame 10, and frame 10 shows the pose again after leaving it.
    d->undo();
    EXPECT_TRUE(d->clips().empty());  // the clip the keys made went with them
    EXPECT_FLOAT_EQ(d->pose().channels[foot].translate.y, 0.0f);
    d->set_frame(1.0f);
    d->key_all();
    d->set_frame(10.0f);
    d->apply_library_pose_as_key(0, false);
    d->set_frame(1.0f);
    EXPECT_FLOAT_EQ(d->pose().channels[foot].translate.y, 0.0f);
    d->set_frame(5.5f);
    EXPECT_GT(d->pose().channels[foot].translate.y, 0.01f);
    EXPECT_LT(d->pose().channels[foot].translate.y, 0.19f);
    d->set_frame(10.0f);
    EXPECT_FLOAT_EQ(d->pose().channels[foot].translate.y, 0.2f);
    EXPECT_FLOAT_EQ(d->pose().channels[control(*d, "L_shoulderFk_ctrl")].rotate.z, 30.0f);

    // Mirrored on frame 20: the right foot and shoulder take the numbers, and the left ones,
    // animated, are keyed back at rest so frame 20 shows the mirrored pose.
    d->set_frame(20.0f);
    d->apply_library_pose_as_key(0, true);
    EXPECT_NEAR(curve(*d->clip(), "R_legIk_ctrl", 1)->key_at(20.0f)->value, 0.2f, 1e-6f);
    EXPECT_NEAR(curve(*d->clip(), "R_shoulderFk_ctrl", 5)->key_at(20.0f)->value, 30.0f, 1e-4f);
    ASSERT_NE(curve(*d->clip(), "L_legIk_ctrl", 1)->key_at(20.0f), nullptr);
    EXPECT_FLOAT_EQ(curve(*d->clip(), "L_legIk_ctrl", 1)->key_at(20.0f)->value, 0.0f);
    d->set_frame(10.0f);
    d->set_frame(20.0f);
    EXPECT_NEAR(d->pose().channels[control(*d, "R_legIk_ctrl")].translate.y, 0.2f, 1e-6f);
    EXPECT_FLOAT_EQ(d->pose().channels[foot].translate.y, 0.0f);

    // With auto-key on, plain Apply keys too (frame 15 gets a key on the left foot).
    d->set_auto_key(true);
    d->set_frame(15.0f);
    d->apply_library_pose(0, false, 1.0f);
    ASSERT_NE(curve(*d->clip(), "L_legIk_ctrl", 1)->key_at(15.0f), nullptr);
    EXPECT_FLOAT_EQ(curve(*d->clip(), "L_legIk_ctrl", 1)->key_at(15.0f)->value, 0.2f);
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{1.0f, 10.0f, 15.0f, 20.0f}));
    d->undo();  // one step each
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{1.0f, 10.0f, 20.0f}));
}

TEST(DocumentPoseKeys, ApplyAsKeyWithSelectedOnlyKeysTheSelection) {
    auto d = test::rigged_sample();
    save_lift_pose(*d);
    d->select_control(control(*d, "L_shoulderFk_ctrl"));
    d->set_frame(5.0f);
    d->apply_library_pose_as_key(0, false, 1.0f, true);
    ASSERT_EQ(d->clip()->controls.size(), 1u);
    EXPECT_EQ(d->clip()->controls.begin()->first, "L_shoulderFk_ctrl");
    EXPECT_FLOAT_EQ(d->pose().channels[control(*d, "L_legIk_ctrl")].translate.y, 0.0f);  // not selected: not posed
}

// Switching at frame 12 with keys on the limb's current controls on frames 1 and 24: frames 11
// and 12 (and 1) look as before the switch, the switch attribute steps on 12, and one undo
// takes it all back. An FK arm goes to IK, an IK leg to FK.
TEST(DocumentPoseKeys, IkFkSwitchKeyedAtAFrameDoesNotPop) {
    struct Case {
        const char* limb;
        const char* keyed[2];  // controls of the limb's current mode, keyed on 1 and 24
        bool translate;
    };
    for (const Case& c : {Case{"L_arm", {"L_shoulderFk_ctrl", "L_elbowFk_ctrl"}, false},
                          Case{"L_leg", {"L_legIk_ctrl", "L_legIk_ctrl"}, true}}) {
        SCOPED_TRACE(c.limb);
        auto d = test::rigged_sample();
        const float height = d->rig()->height;
        const RigModule& limb = module(*d, c.limb);
        const LimbMode mode = limb_mode(d->pose(), limb);
        const int first = control(*d, c.keyed[0]), second = control(*d, c.keyed[1]);
        d->select_control(first);
        d->select_control(second, SelectMode::Add);
        d->set_frame(1.0f);
        RigPose p = d->pose();
        if (c.translate) p.channels[first].translate = {0.02f, 0.05f, 0.08f};
        else p.channels[first].rotate.z = 20.0f, p.channels[second].rotate.z = -30.0f;
        d->set_pose(p, "frame 1");
        d->key_selected();
        d->set_frame(24.0f);
        p = d->pose();
        if (c.translate) p.channels[first].translate = {-0.03f, 0.15f, -0.05f};
        else p.channels[first].rotate.z = 60.0f, p.channels[second].rotate.z = -90.0f;
        d->set_pose(p, "frame 24");
        d->key_selected();
        const std::vector<Clip> keys_before = d->clips();

        std::map<float, std::vector<glm::vec3>> before;
        for (float f : {1.0f, 11.0f, 12.0f}) {
            d->set_frame(f);
            before[f] = deform_joints(*d);
        }
        d->set_frame(12.0f);
        ASSERT_TRUE(d->switch_ikfk_keyed());
        EXPECT_NE(limb_mode(d->pose(), limb), mode);
        EXPECT_LT(max_move(before[12.0f], deform_joints(*d)), 1e-5f * height);  // matched

        for (float f : {1.0f, 11.0f, 12.0f}) {
            d->set_frame(f);
            EXPECT_LT(max_move(before[f], deform_joints(*d)), 1e-5f * height) << "frame " << f;
        }
        // The switch attribute: stepped keys, the old mode on 11 (and until 12), the new on 12.
        const RigAttribute& ikfk = d->rig()->attributes[limb.limb.ikfk];
        const AnimCurve* sw = attribute(*d->clip(), d->rig()->controls[ikfk.control].name, ikfk.name);
        ASSERT_NE(sw, nullptr);
        ASSERT_EQ(sw->keys.size(), 2u);
        EXPECT_EQ(sw->keys[0].frame, 11.0f);
        EXPECT_EQ(sw->keys[1].frame, 12.0f);
        EXPECT_EQ(sw->keys[0].interp, Interpolation::Stepped);
        EXPECT_EQ(sw->keys[1].interp, Interpolation::Stepped);
        d->set_frame(11.9f);
        EXPECT_EQ(limb_mode(d->pose(), limb), mode);
        d->set_frame(12.0f);
        EXPECT_NE(limb_mode(d->pose(), limb), mode);
        // The new mode's controls are keyed on 11 and 12.
        const int target = mode == LimbMode::Fk ? limb.limb.ik_control : limb.limb.fk_controls[0];
        const AnimCurve* t = curve(*d->clip(), d->rig()->controls[target].name, mode == LimbMode::Fk ? 1 : 5);
        ASSERT_NE(t, nullptr);
        EXPECT_NE(t->key_at(11.0f), nullptr);
        EXPECT_NE(t->key_at(12.0f), nullptr);
        // One undo step: the keys and the mode as before.
        d->undo();
        EXPECT_TRUE(same_clips(d->clips(), keys_before));
        EXPECT_EQ(limb_mode(d->pose(), limb), mode);
    }
}

TEST(DocumentPoseKeys, KWithAutoKeyOnIsTheKeyedSwitch) {
    auto d = test::rigged_sample();
    const RigModule& arm = module(*d, "L_arm");
    d->select_control(arm.limb.fk_controls[0]);
    d->set_auto_key(true);
    d->set_frame(8.0f);
    ASSERT_TRUE(d->switch_ikfk());
    EXPECT_EQ(limb_mode(d->pose(), arm), LimbMode::Ik);
    const RigAttribute& ikfk = d->rig()->attributes[arm.limb.ikfk];
    const AnimCurve* sw = attribute(*d->clip(), d->rig()->controls[ikfk.control].name, ikfk.name);
    ASSERT_NE(sw, nullptr);
    ASSERT_EQ(sw->keys.size(), 2u);
    EXPECT_EQ(sw->keys[0].value, 0.0f);    // FK on 7
    EXPECT_EQ(sw->keys[1].value, 100.0f);  // IK on 8
    EXPECT_EQ(sw->keys[1].interp, Interpolation::Stepped);
    // Grabbing the inactive FK control switches back, keyed as well, on frame 16.
    d->set_frame(16.0f);
    EXPECT_TRUE(d->grab_control(arm.limb.fk_controls[1]));
    EXPECT_EQ(limb_mode(d->pose(), arm), LimbMode::Fk);
    ASSERT_EQ(sw->keys.size(), 4u);
    EXPECT_EQ(sw->keys[2].frame, 15.0f);
    EXPECT_EQ(sw->keys[2].value, 100.0f);
    EXPECT_EQ(sw->keys[3].value, 0.0f);
}
