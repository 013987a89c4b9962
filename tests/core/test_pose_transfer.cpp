// Pose transfer between two characters of one template (the bundled biped and CesiumMan):
// rotations kept, translations scaled by the height ratio, the posed limbs turning alike;
// what the target lacks is skipped and reported, attribute values clamped to its range.
#include "core/pose/pose_transfer.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "support/test_support.h"

#include <algorithm>
#include <cmath>

using namespace rs;

namespace {

Rig rig_of(const std::string& path) {
    OpenOptions o;
    o.template_name = "biped";
    o.fit = false;  // the bounds placement: both arms straight out, so their rest frames compare
    return build_scene_rig(open_scene(path, o)).result.rig;
}

float angle_deg(glm::vec3 a, glm::vec3 b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// World direction from joint a to joint b in a pose.
glm::vec3 bone_direction(const Rig& rig, const RigPose& pose, const char* a, const char* b) {
    RigState s;
    s.resize(rig);
    evaluate(rig, pose, s);
    return glm::vec3(joint_world(rig, s, rig.skeleton.find(b))[3]) - glm::vec3(joint_world(rig, s, rig.skeleton.find(a))[3]);
}

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

TEST(PoseTransfer, BipedToCesiumManKeepsRotationsAndScalesTranslations) {
    RS_REQUIRE_SHARED_ASSET(cesium, "CesiumMan.glb");
    const Rig from = rig_of(bundled_sample("biped")), to = rig_of(cesium);
    NamedPose pose;
    pose.controls["L_shoulderFk_ctrl"].rotate = {10.0f, -35.0f, 25.0f};
    pose.controls["L_elbowFk_ctrl"].rotate = {0.0f, 0.0f, 40.0f};
    pose.controls["L_legIk_ctrl"].translate = {0.02f, 0.1f, 0.05f};
    pose.controls["L_legIk_ctrl"].attributes["footRoll"] = 20.0f;
    pose.controls["C_body_ctrl"].translate = {0.0f, -0.08f, 0.0f};
    TransferReport report;
    const NamedPose out = transfer_pose(pose, from, to, &report);

    const float ratio = to.height / from.height;
    EXPECT_FLOAT_EQ(report.scale, ratio);
    EXPECT_GT(std::abs(ratio - 1.0f), 0.05f) << "the two characters should differ in size for this test";
    EXPECT_TRUE(report.missing_controls.empty());
    EXPECT_TRUE(report.missing_attributes.empty());
    EXPECT_TRUE(report.clamped.empty());
    ASSERT_EQ(out.controls.size(), pose.controls.size());
    for (const auto& [name, c] : pose.controls) {
        EXPECT_EQ(out.controls.at(name).rotate, c.rotate) << name;
        for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(out.controls.at(name).translate[k], c.translate[k] * ratio) << name;
        EXPECT_EQ(out.controls.at(name).attributes, c.attributes) << name;
    }

    // The shoulder's rotation swings the upper arm by the same angle in both characters (the
    // same local numbers about alike-oriented frames), and the posed arms point alike as far
    // as their rest arms do.
    const RigPose rest_from = rest_pose(from), rest_to = rest_pose(to);
    const RigPose posed_from = resolve_pose(from, pose, "pose"), posed_to = resolve_pose(to, out, "pose");
    const glm::vec3 a0 = bone_direction(from, rest_from, "L_shoulder_jnt", "L_elbow_jnt");
    const glm::vec3 b0 = bone_direction(to, rest_to, "L_shoulder_jnt", "L_elbow_jnt");
    const glm::vec3 a1 = bone_direction(from, posed_from, "L_shoulder_jnt", "L_elbow_jnt");
    const glm::vec3 b1 = bone_direction(to, posed_to, "L_shoulder_jnt", "L_elbow_jnt");
    EXPECT_GT(angle_deg(a0, a1), 20.0f);
    EXPECT_NEAR(angle_deg(a0, a1), angle_deg(b0, b1), 0.01f);
    EXPECT_LT(angle_deg(a1, b1), angle_deg(a0, b0) + 5.0f);
    // The forearm, after the shoulder and the elbow turned.
    const glm::vec3 fa0 = bone_direction(from, rest_from, "L_elbow_jnt", "L_wrist_jnt");
    const glm::vec3 fb0 = bone_direction(to, rest_to, "L_elbow_jnt", "L_wrist_jnt");
    const glm::vec3 fa1 = bone_direction(from, posed_from, "L_elbow_jnt", "L_wrist_jnt");
    const glm::vec3 fb1 = bone_direction(to, posed_to, "L_elbow_jnt", "L_wrist_jnt");
    EXPECT_LT(angle_deg(fa1, fb1), angle_deg(fa0, fb0) + 5.0f);

    // A raised foot IK lifts the target's ankle by the scaled amount.
    NamedPose up;
    up.controls["L_legIk_ctrl"].translate = {0.0f, 0.1f, 0.0f};
    const NamedPose up_to = transfer_pose(up, from, to, nullptr);
    RigState s0, s1;
    s0.resize(to);
    s1.resize(to);
    evaluate(to, rest_to, s0);
    evaluate(to, resolve_pose(to, up_to, "up"), s1);
    const int ankle = to.skeleton.find("L_ankle_jnt");
    EXPECT_NEAR(joint_world(to, s1, ankle)[3].y - joint_world(to, s0, ankle)[3].y, 0.1f * ratio, 1e-4f);
}

TEST(PoseTransfer, WhatTheTargetLacksIsSkippedAndReported) {
    const Rig biped = rig_of(bundled_sample("biped"));
    OpenOptions o;
    o.template_name = "quadruped";
    const Rig quad = build_scene_rig(open_scene(bundled_sample("quadruped"), o)).result.rig;
    NamedPose pose;
    pose.controls["C_tail2_ctrl"].rotate = {0.0f, 0.0f, 30.0f};
    pose.controls["L_legIk_ctrl"].attributes["footRoll"] = 20.0f;
    pose.controls["L_armSettings_ctrl"].attributes["ikFk"] = 250.0f;  // beyond the target's 0..100
    pose.controls["L_armSettings_ctrl"].attributes["wobble"] = 1.0f;
    pose.controls["L_armIk_ctrl"].translate = {0.1f, 0.0f, 0.0f};
    TransferReport report;
    const NamedPose out = transfer_pose(pose, quad, biped, &report);
    EXPECT_EQ(report.missing_controls, std::vector<std::string>{"C_tail2_ctrl"});
    EXPECT_EQ(report.missing_attributes, std::vector<std::string>{"L_armSettings_ctrl.wobble"});
    EXPECT_EQ(report.clamped, std::vector<std::string>{"L_armSettings_ctrl.ikFk: 250 -> 100"});
    EXPECT_EQ(out.controls.count("C_tail2_ctrl"), 0u);
    EXPECT_EQ(out.controls.at("L_armSettings_ctrl").attributes.at("ikFk"), 100.0f);
    EXPECT_EQ(out.controls.at("L_legIk_ctrl").attributes.at("footRoll"), 20.0f);
    EXPECT_NO_THROW(resolve_pose(biped, out, "transferred"));  // valid for the target
    EXPECT_NEAR(out.controls.at("L_armIk_ctrl").translate.x, 0.1f * biped.height / quad.height, 1e-6f);
    EXPECT_TRUE(contains(report.missing_controls, "C_tail2_ctrl"));
}
