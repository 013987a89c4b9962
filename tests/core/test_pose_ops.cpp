// Pose blending (rotations as rotations), reset, applying a named pose partially or mirrored,
// and mirroring twice giving back the pose, on both bundled samples.
#include "core/base/input_error.h"
#include "core/pose/pose_ops.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/mirror_pose.h"
#include "support/test_support.h"

#include <cmath>

using namespace rs;

namespace {

Rig sample_rig(const std::string& name) { return build_scene_rig(open_scene(bundled_sample(name))).result.rig; }

// Angle (degrees) and unit axis of a rotation.
float angle_deg(const glm::quat& q) { return glm::degrees(2.0f * std::acos(std::min(1.0f, std::abs(q.w)))); }
glm::vec3 axis_of(const glm::quat& q) { return glm::normalize(glm::vec3(q.x, q.y, q.z) * (q.w < 0.0f ? -1.0f : 1.0f)); }

// A deterministic "random" pose touching every control and attribute: rotations within
// +-60 degrees, translations within +-0.1 m, attributes anywhere in their range.
RigPose random_ish_pose(const Rig& rig) {
    RigPose pose = rest_pose(rig);
    unsigned s = 12345u;
    auto next = [&s] {  // uniform in [-1, 1)
        s = s * 1664525u + 1013904223u;
        return float(s >> 8) / float(1u << 23) - 1.0f;
    };
    for (ControlChannels& ch : pose.channels) {
        ch.rotate = 60.0f * glm::vec3(next(), next(), next());
        ch.translate = 0.1f * glm::vec3(next(), next(), next());
    }
    for (size_t a = 0; a < rig.attributes.size(); ++a) {
        const RigAttribute& at = rig.attributes[a];
        float v = at.min + (at.max - at.min) * 0.5f * (next() + 1.0f);
        if (at.unit == AttributeUnit::Toggle || at.unit == AttributeUnit::Choice) v = std::round(v);
        pose.attributes[a] = v;
    }
    return pose;
}

}  // namespace

TEST(PoseOps, HalfOfA170DegreeTurnIs85DegreesAboutTheSameAxis) {
    const Rig rig = sample_rig("biped");
    const int c = rig.find_control("L_shoulderFk_ctrl");
    ASSERT_GE(c, 0);
    RigPose to = rest_pose(rig);
    to.channels[c].rotate = {0.0f, 170.0f, 0.0f};
    const RigPose half = blend_poses(rig, rest_pose(rig), to, 0.5f);
    EXPECT_NEAR(half.channels[c].rotate.x, 0.0f, 1e-3f);
    EXPECT_NEAR(half.channels[c].rotate.y, 85.0f, 1e-3f);
    EXPECT_NEAR(half.channels[c].rotate.z, 0.0f, 1e-3f);
    // A compound rotation in the control's own order: half the angle about the same axis (a
    // per-channel lerp of the Euler angles would leave the axis).
    to.channels[c].rotate = {30.0f, -70.0f, 110.0f};
    const glm::quat q = euler_to_quat(to.channels[c].rotate, rig.controls[c].order);
    const glm::quat h = euler_to_quat(blend_poses(rig, rest_pose(rig), to, 0.5f).channels[c].rotate, rig.controls[c].order);
    EXPECT_NEAR(angle_deg(h), 0.5f * angle_deg(q), 1e-3f);
    EXPECT_GT(glm::dot(axis_of(h), axis_of(q)), 0.99999f);
    const glm::vec3 lerped = 0.5f * to.channels[c].rotate;
    EXPECT_GT(glm::length(blend_poses(rig, rest_pose(rig), to, 0.5f).channels[c].rotate - lerped), 1.0f);
}

TEST(PoseOps, BlendEndsAreExactAndAttributesLerpOrSwitch) {
    const Rig rig = sample_rig("biped");
    const RigPose a = random_ish_pose(rig);
    RigPose b = rest_pose(rig);
    const int foot = rig.find_control("L_legIk_ctrl");
    b.channels[foot].translate = {0.0f, 0.2f, 0.0f};
    EXPECT_EQ(blend_poses(rig, a, b, 0.0f).channels[foot].translate, a.channels[foot].translate);
    EXPECT_EQ(blend_poses(rig, a, b, 1.0f).attributes, b.attributes);
    EXPECT_EQ(blend_poses(rig, a, b, 1.5f).channels[foot].translate, b.channels[foot].translate);  // clamped
    const RigPose q = blend_poses(rig, a, b, 0.25f);
    EXPECT_NEAR(q.channels[foot].translate.y, 0.75f * a.channels[foot].translate.y + 0.05f, 1e-6f);

    const int settings = rig.find_control("L_armSettings_ctrl");
    const int ikfk = rig.find_attribute(settings, "ikFk"), stretch = rig.find_attribute(settings, "stretch");
    const int space = rig.find_attribute(rig.find_control("C_head_ctrl"), "headSpace");
    ASSERT_GE(ikfk, 0);
    ASSERT_GE(stretch, 0);
    ASSERT_GE(space, 0);
    RigPose from = rest_pose(rig), to = rest_pose(rig);
    from.attributes[ikfk] = 0.0f, to.attributes[ikfk] = 100.0f;   // percent: lerp
    from.attributes[stretch] = 0.0f, to.attributes[stretch] = 1.0f;  // toggle: switch at 0.5
    from.attributes[space] = 0.0f, to.attributes[space] = 2.0f;      // choice: switch at 0.5
    EXPECT_FLOAT_EQ(blend_poses(rig, from, to, 0.3f).attributes[ikfk], 30.0f);
    EXPECT_EQ(blend_poses(rig, from, to, 0.49f).attributes[stretch], 0.0f);
    EXPECT_EQ(blend_poses(rig, from, to, 0.5f).attributes[stretch], 1.0f);
    EXPECT_EQ(blend_poses(rig, from, to, 0.49f).attributes[space], 0.0f);
    EXPECT_EQ(blend_poses(rig, from, to, 0.5f).attributes[space], 2.0f);
}

TEST(PoseOps, ResetControlsZeroesChannelsAndRestoresDefaults) {
    const Rig rig = sample_rig("biped");
    RigPose pose = random_ish_pose(rig);
    const RigPose before = pose;
    const int foot = rig.find_control("L_legIk_ctrl"), hand = rig.find_control("R_hand_ctrl");
    reset_controls(rig, pose, {foot, hand, -3, 9999});
    const RigPose rest = rest_pose(rig);
    for (int c : {foot, hand}) {
        EXPECT_EQ(pose.channels[c].translate, glm::vec3(0.0f));
        EXPECT_EQ(pose.channels[c].rotate, glm::vec3(0.0f));
        for (int a : rig.controls[c].attributes) EXPECT_EQ(pose.attributes[a], rest.attributes[a]) << rig.attributes[a].name;
    }
    const int other = rig.find_control("L_legPole_ctrl");
    EXPECT_EQ(pose.channels[other].translate, before.channels[other].translate);
    EXPECT_FALSE(rig.controls[hand].attributes.empty());
}

TEST(PoseOps, ApplyNamedPoseBlendsInPartiallyAndMirrored) {
    const Rig rig = sample_rig("biped");
    NamedPose named;
    named.controls["L_legIk_ctrl"].translate = {0.0f, 0.1f, 0.0f};
    named.controls["L_legIk_ctrl"].attributes["footRoll"] = 20.0f;
    const int left = rig.find_control("L_legIk_ctrl"), right = rig.find_control("R_legIk_ctrl");
    const int left_roll = rig.find_attribute(left, "footRoll"), right_roll = rig.find_attribute(right, "footRoll");
    const RigPose half = apply_named_pose(rig, rest_pose(rig), named, {0.5f, false}, "lib");
    EXPECT_NEAR(half.channels[left].translate.y, 0.05f, 1e-7f);
    EXPECT_FLOAT_EQ(half.attributes[left_roll], 10.0f);
    EXPECT_EQ(half.channels[right].translate, glm::vec3(0.0f));
    const RigPose mirrored = apply_named_pose(rig, rest_pose(rig), named, {1.0f, true}, "lib");
    EXPECT_EQ(mirrored.channels[left].translate, glm::vec3(0.0f));  // rest mirrors to rest exactly
    EXPECT_EQ(capture_pose(rig, mirrored).controls.size(), 1u);
    EXPECT_NEAR(std::abs(mirrored.channels[right].translate.y), 0.1f, 1e-6f);
    EXPECT_FLOAT_EQ(mirrored.attributes[right_roll], 20.0f);
    named.controls["L_nope_ctrl"] = {};
    try {
        apply_named_pose(rig, rest_pose(rig), named, {}, "lib");
        ADD_FAILURE() << "no error for an unknown control";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("L_nope_ctrl"), std::string::npos) << e.what();
    }
}

TEST(PoseOps, MirroringTwiceGivesThePoseBack) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Rig rig = sample_rig(sample);
        const RigPose pose = random_ish_pose(rig);
        const RigPose once = mirror_pose(rig, pose);
        const RigPose twice = mirror_pose(rig, once);
        int moved = 0;
        for (size_t c = 0; c < rig.controls.size(); ++c) {
            const std::string& name = rig.controls[c].name;
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(twice.channels[c].rotate[k], pose.channels[c].rotate[k], 1e-4f) << sample << " " << name;
                EXPECT_NEAR(twice.channels[c].translate[k], pose.channels[c].translate[k], 1e-6f) << sample << " " << name;
            }
            moved += glm::length(once.channels[c].rotate - pose.channels[c].rotate) > 1.0f;
        }
        EXPECT_GT(moved, int(rig.controls.size()) / 2) << sample << ": mirroring once changed too little";
        for (size_t a = 0; a < rig.attributes.size(); ++a) EXPECT_EQ(twice.attributes[a], pose.attributes[a]) << rig.attributes[a].name;
    }
}
