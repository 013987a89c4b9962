// The one-click rig: skeleton orientation, the limb modules (IK, stretch, lock, foot roll),
// mirroring, IK/FK matching, removable modules, determinism. Numbers, not "it ran".
#include "core/base/names.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/build_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/ikfk_match.h"
#include "core/rig/mirror_pose.h"

#include <set>
#include "support/test_support.h"

#include <cmath>
#include <cstring>
#include <random>

using namespace rs;

namespace {

struct Built {
    Scene scene;
    Rig rig;
    RigPose pose;
    RigState state;
    float h = 1.0f;
};

Built build(const std::string& sample, const BuildOptions& options = {}) {
    Built b;
    b.scene = open_scene(bundled_sample(sample));
    b.rig = build_scene_rig(b.scene, options).result.rig;
    b.pose = rest_pose(b.rig);
    b.state.resize(b.rig);
    b.h = b.rig.height;
    return b;
}

glm::vec3 joint_pos(const Built& b, const std::string& name) {
    const int j = b.rig.skeleton.find(name);
    EXPECT_GE(j, 0) << name;
    return glm::vec3(b.state.world[b.rig.deform_nodes[j]][3]);
}

int attr(const Built& b, const std::string& control, const std::string& name) {
    const int a = b.rig.find_attribute(b.rig.find_control(control), name);
    EXPECT_GE(a, 0) << control << "." << name;
    return a;
}

ControlChannels& channels(Built& b, const std::string& control) {
    const int c = b.rig.find_control(control);
    EXPECT_GE(c, 0) << control;
    return b.pose.channels[c];
}

glm::vec3 control_world(const Built& b, const std::string& control) {
    return glm::vec3(b.state.world[b.rig.controls[b.rig.find_control(control)].node][3]);
}

int module_index(const Rig& rig, const std::string& name) {
    for (size_t i = 0; i < rig.modules.size(); ++i)
        if (rig.modules[i].name == name) return int(i);
    return -1;
}

void expect_all_finite(const Built& b) {
    for (const glm::mat4& m : b.state.world)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(m[c][r]));
}

}  // namespace

TEST(RigBuild, SkeletonCountsOnBothSamples) {
    Built biped = build("biped");
    // 76 widgets, 6 of them foot pivots; the arms add two forearm twist joints each.
    EXPECT_EQ(biped.rig.skeleton.joints.size(), 70u + 4u);
    EXPECT_EQ(biped.rig.skeleton.pivots.size(), 6u);
    Built dog = build("quadruped");
    EXPECT_EQ(dog.rig.skeleton.joints.size(), 61u - 12u);
    EXPECT_EQ(dog.rig.skeleton.pivots.size(), 12u);
    for (const Built* b : {&biped, &dog}) {
        EXPECT_GE(b->rig.find_control("C_root_ctrl"), 0);
        EXPECT_GE(b->rig.find_control("C_body_ctrl"), 0);
        EXPECT_EQ(b->rig.deform_nodes.size(), b->rig.skeleton.joints.size());
        for (int n : b->rig.deform_nodes) EXPECT_GE(n, 0);
    }
}

TEST(RigBuild, JointsAimAtTheirChildAndRightSideIsTheBehaviourMirror) {
    Built b = build("biped");
    const Skeleton& s = b.rig.skeleton;
    for (const char* name : {"L_shoulder_jnt", "L_elbow_jnt", "L_hip_jnt", "L_knee_jnt", "C_spine1_jnt"}) {
        const int j = s.find(name);
        ASSERT_GE(j, 0);
        int child = -1;
        for (size_t k = 0; k < s.joints.size(); ++k)
            if (s.joints[k].parent == j && s.joints[k].module == s.joints[j].module && s.joints[k].widget != "") child = int(k);
        ASSERT_GE(child, 0) << name;
        const glm::vec3 x(s.joints[j].rest[0]);
        const glm::vec3 bone = glm::normalize(s.joints[child].position() - s.joints[j].position());
        EXPECT_NEAR(glm::dot(x, bone), 1.0f, 1e-5f) << name;
        // Right partner: -M * left frame, exactly mirrored axes.
        const int r = s.find(std::string("R") + (name + 1));
        if (name[0] == 'L') {
            ASSERT_GE(r, 0);
            for (int axis = 0; axis < 3; ++axis) {
                const glm::vec3 l(s.joints[j].rest[axis]), rr(s.joints[r].rest[axis]);
                EXPECT_NEAR(rr.x, l.x, 1e-5f);
                EXPECT_NEAR(rr.y, -l.y, 1e-5f);
                EXPECT_NEAR(rr.z, -l.z, 1e-5f);
            }
        }
        EXPECT_NEAR(glm::determinant(glm::mat3(s.joints[j].rest)), 1.0f, 1e-5f);
    }
    // The knee's Z is the leg plane's normal: perpendicular to both leg bones.
    const glm::vec3 z(s.joints[s.find("L_knee_jnt")].rest[2]);
    EXPECT_NEAR(glm::dot(z, glm::normalize(s.joints[s.find("L_knee_jnt")].position() - s.joints[s.find("L_hip_jnt")].position())), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(z, glm::normalize(s.joints[s.find("L_ankle_jnt")].position() - s.joints[s.find("L_knee_jnt")].position())), 0.0f, 1e-5f);
}

TEST(RigBuild, RestPoseGivesTheSkeletonExactlyInIkAndInFk) {
    for (const char* sample : {"biped", "quadruped", "quadruped, stifles above the hips"})
    for (float ikfk : {0.0f, 100.0f}) {
        Built b = build(std::strchr(sample, ',') ? "quadruped" : sample);
        if (std::strchr(sample, ',')) {  // a rest leg folded past a right angle at the hip
            WidgetSet& w = b.scene.project.widgets;
            for (const char* side : {"L_", "R_"}) {
                const glm::vec3 hip = w.widgets[w.find(std::string(side) + "hip_wdg")].position;
                glm::vec3& stifle = w.widgets[w.find(std::string(side) + "stifle_wdg")].position;
                stifle.y = hip.y + 0.5f * (hip.y - stifle.y);
            }
            b.rig = build_scene_rig(b.scene).result.rig;
            b.pose = rest_pose(b.rig);
            b.state.resize(b.rig);
        }
        for (const RigModule& m : b.rig.modules)
            if (m.has_ik()) b.pose.attributes[m.limb.ikfk] = ikfk;  // no pop when switching at rest
        evaluate(b.rig, b.pose, b.state);
        for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j) {
            const glm::mat4& w = b.state.world[b.rig.deform_nodes[j]];
            const glm::mat4& r = b.rig.skeleton.joints[j].rest;
            for (int c = 0; c < 4; ++c)
                for (int k = 0; k < 3; ++k)
                    ASSERT_NEAR(w[c][k], r[c][k], c == 3 ? 1e-5f * b.h : 1e-5f) << sample << " " << b.rig.skeleton.joints[j].name;
        }
    }
}

TEST(RigBuild, ArmIkReachesTheTargetWithTheElbowInThePolePlane) {
    Built b = build("biped");
    b.pose.attributes[attr(b, "L_armSettings_ctrl", "ikFk")] = 100.0f;
    channels(b, "L_armIk_ctrl").translate = glm::vec3(-0.1f, 0.05f, 0.08f) * b.h;  // in its frame
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 target = control_world(b, "L_armIk_ctrl"), pole = control_world(b, "L_armPole_ctrl");
    const glm::vec3 s = joint_pos(b, "L_shoulder_jnt"), e = joint_pos(b, "L_elbow_jnt"), w = joint_pos(b, "L_wrist_jnt");
    EXPECT_LT(glm::length(w - target), 1e-5f * b.h);
    const glm::vec3 n = glm::normalize(glm::cross(target - s, pole - s));
    EXPECT_LT(std::fabs(glm::dot(e - s, n)), 1e-5f * b.h);
    // Bone lengths kept (no stretch).
    const Skeleton& sk = b.rig.skeleton;
    EXPECT_NEAR(glm::length(e - s), glm::length(sk.joints[sk.find("L_elbow_jnt")].position() - sk.joints[sk.find("L_shoulder_jnt")].position()), 1e-5f * b.h);
    // The forearm twist joints lie on the forearm at a third and two thirds.
    EXPECT_LT(glm::length(joint_pos(b, "L_forearmTwist1_jnt") - glm::mix(e, w, 1.0f / 3.0f)), 1e-5f * b.h);
    expect_all_finite(b);
}

TEST(RigBuild, UnreachableTargetStraightensOrStretchesByXOverC) {
    Built b = build("biped");
    b.pose.attributes[attr(b, "L_armSettings_ctrl", "ikFk")] = 100.0f;
    channels(b, "L_armIk_ctrl").translate = glm::vec3(0.4f, 0.0f, 0.0f) * b.h;  // along the arm, past its reach
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 s = joint_pos(b, "L_shoulder_jnt"), e = joint_pos(b, "L_elbow_jnt"), w = joint_pos(b, "L_wrist_jnt");
    const glm::vec3 target = control_world(b, "L_armIk_ctrl");
    const float c = glm::length(e - s) + glm::length(w - e), x = glm::length(target - s);
    ASSERT_GT(x, c);
    EXPECT_NEAR(glm::length(w - s), c, 1e-5f * b.h);  // straight, at full length, aimed at the target
    EXPECT_NEAR(glm::dot(glm::normalize(w - s), glm::normalize(target - s)), 1.0f, 1e-6f);
    b.pose.attributes[attr(b, "L_armSettings_ctrl", "stretch")] = 1.0f;
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 s2 = joint_pos(b, "L_shoulder_jnt"), e2 = joint_pos(b, "L_elbow_jnt"), w2 = joint_pos(b, "L_wrist_jnt");
    EXPECT_LT(glm::length(w2 - target), 1e-5f * b.h);
    EXPECT_NEAR(glm::length(e2 - s2) / glm::length(e - s), x / c, 1e-4f);  // scale X / C
}

TEST(RigBuild, ElbowLockPinsTheElbowToThePole) {
    Built b = build("biped");
    b.pose.attributes[attr(b, "L_armSettings_ctrl", "ikFk")] = 100.0f;
    b.pose.attributes[attr(b, "L_armSettings_ctrl", "elbowLock")] = 100.0f;
    channels(b, "L_armIk_ctrl").translate = glm::vec3(-0.1f, -0.1f, 0.1f) * b.h;
    evaluate(b.rig, b.pose, b.state);
    EXPECT_LT(glm::length(joint_pos(b, "L_elbow_jnt") - control_world(b, "L_armPole_ctrl")), 1e-5f * b.h);
    EXPECT_LT(glm::length(joint_pos(b, "L_wrist_jnt") - control_world(b, "L_armIk_ctrl")), 1e-5f * b.h);
}

TEST(RigBuild, FootRollHeelThenBallThenToe) {
    Built b = build("biped");
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 ankle0 = joint_pos(b, "L_ankle_jnt"), ball0 = joint_pos(b, "L_ball_jnt"), toe0 = joint_pos(b, "L_toe_jnt");
    const int roll = attr(b, "L_legIk_ctrl", "footRoll");
    b.pose.attributes[roll] = 20.0f;  // below the toe break: pivots on the ball
    evaluate(b.rig, b.pose, b.state);
    EXPECT_GT(joint_pos(b, "L_ankle_jnt").y, ankle0.y + 0.005f * b.h);  // the heel lifts
    EXPECT_LT(glm::length(joint_pos(b, "L_ball_jnt") - ball0), 1e-5f * b.h);  // the ball stays planted
    EXPECT_LT(glm::length(joint_pos(b, "L_toe_jnt") - toe0), 1e-5f * b.h);
    b.pose.attributes[roll] = 60.0f;  // past the break: pivots on the toe tip
    evaluate(b.rig, b.pose, b.state);
    EXPECT_GT(joint_pos(b, "L_ball_jnt").y, ball0.y + 0.005f * b.h);
    EXPECT_LT(glm::length(joint_pos(b, "L_toe_jnt") - toe0), 1e-5f * b.h);
    b.pose.attributes[roll] = -20.0f;  // negative: rocks back on the heel, toes up
    evaluate(b.rig, b.pose, b.state);
    EXPECT_GT(joint_pos(b, "L_toe_jnt").y, toe0.y + 0.005f * b.h);
    expect_all_finite(b);
}

TEST(RigBuild, MirroredPoseGivesMirrorImageJoints) {
    for (const char* sample : {"biped", "quadruped"}) {
    SCOPED_TRACE(sample);
    Built b = build(sample);
    const bool biped = std::string(sample) == "biped";
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> deg(-40.0f, 40.0f), dist(-0.05f, 0.05f);
    for (size_t c = 0; c < b.rig.controls.size(); ++c) {
        const RigControl& ctrl = b.rig.controls[c];
        if (ctrl.side != Side::Left && ctrl.kind != "body") continue;
        if (ctrl.rotate) b.pose.channels[c].rotate = {deg(rng), deg(rng), deg(rng)};
        if (ctrl.translate) b.pose.channels[c].translate = glm::vec3(dist(rng), dist(rng), dist(rng)) * b.h;
    }
    if (biped) {
        b.pose.attributes[attr(b, "L_legIk_ctrl", "footRoll")] = 25.0f;
        b.pose.attributes[attr(b, "L_armSettings_ctrl", "ikFk")] = 100.0f;
    } else {  // the hind paw lifted far enough for the hock spring to turn the hock
        channels(b, "L_hindLegIk_ctrl").translate += glm::vec3(0.0f, 0.15f, 0.05f) * b.h;
        const int spring = attr(b, "L_hindLegIk_ctrl", "hockSpring");
        b.pose.attributes[spring] = 0.0f;
        evaluate(b.rig, b.pose, b.state);
        const glm::vec3 rigid = joint_pos(b, "L_hock_jnt");
        b.pose.attributes[spring] = 25.0f;
        evaluate(b.rig, b.pose, b.state);
        EXPECT_GT(glm::length(joint_pos(b, "L_hock_jnt") - rigid), 0.01f * b.h);  // the spring is at work
    }
    evaluate(b.rig, b.pose, b.state);
    std::vector<glm::vec3> before;
    for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j) before.push_back(glm::vec3(b.state.world[b.rig.deform_nodes[j]][3]));
    b.pose = mirror_pose(b.rig, b.pose);
    evaluate(b.rig, b.pose, b.state);
    for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j) {
        const int partner = b.rig.skeleton.find(mirror_name(b.rig.skeleton.joints[j].name));
        ASSERT_GE(partner, 0);
        const glm::vec3 p(b.state.world[b.rig.deform_nodes[partner]][3]);
        EXPECT_LT(glm::length(p - glm::vec3(-before[j].x, before[j].y, before[j].z)), 1e-4f * b.h) << b.rig.skeleton.joints[j].name;
    }
    }
}

TEST(RigBuild, IkFkSwitchDoesNotMoveTheJoints) {
    Built b = build("biped");
    for (const char* module : {"L_arm", "R_leg"}) {
        const int m = module_index(b.rig, module);
        ASSERT_GE(m, 0);
        const LimbRoles& r = b.rig.modules[m].limb;
        b.pose.attributes[r.ikfk] = 100.0f;
        b.pose.channels[r.ik_control].translate = glm::vec3(0.05f, 0.08f, 0.06f) * b.h;
        b.pose.channels[r.ik_control].rotate = {10.0f, 20.0f, -15.0f};
        evaluate(b.rig, b.pose, b.state);
        std::vector<glm::mat4> ik = b.state.world;
        switch_to_fk(b.rig, b.pose, b.state, m);
        evaluate(b.rig, b.pose, b.state);
        EXPECT_EQ(b.pose.attributes[r.ikfk], 0.0f);
        for (int k = 0; k < 4 && r.joints[k] >= 0; ++k) {
            const int n = b.rig.deform_nodes[r.joints[k]];
            EXPECT_LT(glm::length(glm::vec3(b.state.world[n][3] - ik[n][3])), 1e-4f * b.h) << module << k;
        }
        // FK to IK: bend the FK chain, switch, and the joints stay.
        b.pose.channels[r.fk_controls[1]].rotate.z += 25.0f;
        evaluate(b.rig, b.pose, b.state);
        std::vector<glm::mat4> fk = b.state.world;
        switch_to_ik(b.rig, b.pose, b.state, m);
        evaluate(b.rig, b.pose, b.state);
        EXPECT_EQ(b.pose.attributes[r.ikfk], 100.0f);
        for (int k = 0; k < 3; ++k) {
            const int n = b.rig.deform_nodes[r.joints[k]];
            EXPECT_LT(glm::length(glm::vec3(b.state.world[n][3] - fk[n][3])), 1e-4f * b.h) << module << k;
        }
    }
}

TEST(RigBuild, RemovingAnyModuleLeavesARigThatEvaluates) {
    const Built full = build("quadruped");
    for (const RigModule& m : full.rig.modules) {
        BuildOptions options;
        options.removed_modules.insert(m.name);
        Built b = build("quadruped", options);
        EXPECT_EQ(b.rig.skeleton.joints.size(), full.rig.skeleton.joints.size()) << m.name;
        evaluate(b.rig, b.pose, b.state);
        expect_all_finite(b);
        for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j)
            ASSERT_LT(glm::length(glm::vec3(b.state.world[b.rig.deform_nodes[j]][3]) - b.rig.skeleton.joints[j].position()), 1e-5f * b.h);
        if (m.type != "root") {
            EXPECT_EQ(module_index(b.rig, m.name), -1) << m.name;
        }
    }
}

TEST(RigBuild, ZeroLengthBoneIsAnErrorNamingBothWidgets) {
    Scene scene = open_scene(bundled_sample("biped"));
    WidgetSet& w = scene.project.widgets;
    w.move(w.find("L_knee_wdg"), w.widgets[w.find("L_hip_wdg")].position);
    try {
        build_scene_rig(scene);
        FAIL() << "no error";
    } catch (const BuildError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("L_knee_wdg"), std::string::npos) << msg;
        EXPECT_NE(msg.find("L_hip_wdg"), std::string::npos) << msg;
    }
}

TEST(RigBuild, BuildAndEvaluationAreDeterministic) {
    Built a = build("quadruped"), b = build("quadruped");
    ASSERT_EQ(a.rig.nodes.size(), b.rig.nodes.size());
    for (size_t c = 0; c < a.rig.controls.size(); ++c) a.pose.channels[c].rotate = b.pose.channels[c].rotate = {5.0f, -7.0f, 11.0f};
    evaluate(a.rig, a.pose, a.state);
    evaluate(b.rig, b.pose, b.state);
    evaluate(b.rig, b.pose, b.state);
    EXPECT_EQ(std::memcmp(a.state.world.data(), b.state.world.data(), a.state.world.size() * sizeof(glm::mat4)), 0);
}

TEST(RigBuild, EveryControlZeroAtRestAndAttributesInRange) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        for (const RigAttribute& a : b.rig.attributes) {
            EXPECT_LE(a.min, a.default_value) << a.name;
            EXPECT_GE(a.max, a.default_value) << a.name;
            if (a.unit == AttributeUnit::Degrees) {
                EXPECT_EQ(a.default_value, 0.0f) << a.name;
                EXPECT_EQ(a.min, -180.0f) << a.name;
                EXPECT_EQ(a.max, 180.0f) << a.name;
            }
        }
        // Names follow the scheme and are unique.
        std::set<std::string> names;
        for (const RigControl& c : b.rig.controls) {
            EXPECT_TRUE(names.insert(c.name).second) << c.name;
            const auto parts = parse_name(c.name);
            ASSERT_TRUE(parts.has_value()) << c.name;
            EXPECT_EQ(parts->kind, NodeKind::Control) << c.name;
        }
    }
}

TEST(RigBuild, QuadrupedHindLegIkAndHockAngle) {
    Built b = build("quadruped");
    const int m = module_index(b.rig, "L_hindLeg");
    ASSERT_GE(m, 0);
    const LimbRoles& r = b.rig.modules[m].limb;
    EXPECT_EQ(b.pose.attributes[r.ikfk], 100.0f);  // legs start in IK
    b.pose.channels[r.ik_control].translate = glm::vec3(0.0f, 0.08f, 0.05f) * b.h;
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 paw = joint_pos(b, "L_hindPaw_jnt");
    EXPECT_LT(glm::length(paw - control_world(b, "L_hindLegIk_ctrl")), 1e-4f * b.h);
    const glm::vec3 hock0 = joint_pos(b, "L_hock_jnt");
    b.pose.attributes[attr(b, "L_hindLegIk_ctrl", "hockAngle")] = 20.0f;
    evaluate(b.rig, b.pose, b.state);
    EXPECT_GT(glm::length(joint_pos(b, "L_hock_jnt") - hock0), 0.005f * b.h);  // the hock swings about the paw
    EXPECT_LT(glm::length(joint_pos(b, "L_hindPaw_jnt") - paw), 1e-4f * b.h);   // the paw stays planted
    expect_all_finite(b);
}

// The hock spring: a paw lifted far folds the hock by hockSpring% of the stifle's fold past
// rest (the hock target turns about the paw by that angle), the paw stays on its control, and
// at 0% the target keeps its place on the paw. Switching to FK and back moves no joint.
TEST(RigBuild, HockSpringFoldsTheHockWithTheStifle) {
    Built b = build("quadruped");
    const LimbRoles& r = b.rig.modules[module_index(b.rig, "L_hindLeg")].limb;
    const int spring = attr(b, "L_hindLegIk_ctrl", "hockSpring");
    EXPECT_EQ(b.pose.attributes[spring], 100.0f);
    const Skeleton& sk = b.rig.skeleton;
    const auto rest = [&](const char* n) { return sk.joints[sk.find(n)].position(); };
    const auto angle = [](glm::vec3 a, glm::vec3 m, glm::vec3 e) { return glm::degrees(std::acos(glm::dot(glm::normalize(a - m), glm::normalize(e - m)))); };
    const float rest_stifle = angle(rest("L_hip_jnt"), rest("L_stifle_jnt"), rest("L_hock_jnt"));
    b.pose.channels[r.ik_control].translate = glm::vec3(0.0f, 0.2f, 0.08f) * b.h;
    for (float w : {0.0f, 25.0f, 100.0f}) {
        b.pose.attributes[spring] = w;
        evaluate(b.rig, b.pose, b.state);
        const glm::vec3 paw = joint_pos(b, "L_hindPaw_jnt"), hock = joint_pos(b, "L_hock_jnt");
        EXPECT_LT(glm::length(paw - control_world(b, "L_hindLegIk_ctrl")), 1e-4f * b.h) << w;
        const float fold = rest_stifle - angle(joint_pos(b, "L_hip_jnt"), joint_pos(b, "L_stifle_jnt"), hock);
        // The metatarsus (paw to hock) against its direction with the spring off.
        b.pose.attributes[spring] = 0.0f;
        evaluate(b.rig, b.pose, b.state);
        const float turn = angle(joint_pos(b, "L_hock_jnt"), joint_pos(b, "L_hindPaw_jnt"), hock);
        std::printf("hockSpring %.0f%%: the stifle folds %.1f deg past rest, the hock target turns %.1f deg\n", w, fold, turn);
        EXPECT_GT(fold, 20.0f) << w;
        EXPECT_NEAR(turn, 0.01f * w * fold, 0.2f) << w;
    }
    // FK to IK and back with the spring on (part way, and the default's whole fold): the joints
    // stay.
    const RigPose lifted = b.pose;
    for (float w : {25.0f, 100.0f}) {
        SCOPED_TRACE(w);
        b.pose = lifted;
        b.pose.attributes[spring] = w;
        evaluate(b.rig, b.pose, b.state);
        const std::vector<glm::mat4> ik = b.state.world;
        const int m = module_index(b.rig, "L_hindLeg");
        switch_to_fk(b.rig, b.pose, b.state, m);
        evaluate(b.rig, b.pose, b.state);
        for (int k = 0; k < 4; ++k) {
            const int n = b.rig.deform_nodes[r.joints[k]];
            EXPECT_LT(glm::length(glm::vec3(b.state.world[n][3] - ik[n][3])), 1e-4f * b.h) << k;
        }
        // The stifle bent further in FK: the spring's turn changes with the new fold, and the
        // switch must still land every joint where FK has it.
        b.pose.channels[r.fk_controls[1]].rotate.z += 20.0f;
        evaluate(b.rig, b.pose, b.state);
        const std::vector<glm::mat4> fk = b.state.world;
        switch_to_ik(b.rig, b.pose, b.state, m);
        evaluate(b.rig, b.pose, b.state);
        for (int k = 0; k < 4; ++k) {
            const int n = b.rig.deform_nodes[r.joints[k]];
            EXPECT_LT(glm::length(glm::vec3(b.state.world[n][3] - fk[n][3])), 1e-4f * b.h) << k;
        }
    }
}

TEST(RigBuild, BuildsOnTheSharedCharactersFromTemplatePlacedWidgets) {
    RS_REQUIRE_SHARED_ASSET(probe, "Fox.glb");
    struct Case {
        const char* file;
        const char* template_name;
        Axes axes;
    };
    const Case cases[] = {{"CesiumMan.glb", "biped", {}}, {"RiggedFigure.glb", "biped", {}},
                          {"Quaternius_ModularMen_Casual.glb", "biped", {}}, {"makehuman_body.obj", "biped", {}},
                          {"Fox.glb", "quadruped", {}}, {"Quaternius_Wolf.glb", "quadruped", {}},
                          {"Quaternius_ShibaInu.glb", "quadruped", {}}, {"spot.obj", "quadruped", {"-Z", "+Y"}},
                          // the kinds ../shared/assets/README.md gives the other eight
                          {"Quaternius_Trex.glb", "biped", {}}, {"Quaternius_George.glb", "biped", {}},
                          {"Quaternius_platformer_game_Character.glb", "biped", {}}, {"Quaternius_Bull.glb", "quadruped", {}},
                          {"Quaternius_Husky.glb", "quadruped", {}}, {"Quaternius_Donkey.glb", "quadruped", {}},
                          {"Quaternius_Stegosaurus.glb", "quadruped", {}}, {"Quaternius_Rat.glb", "quadruped", {}}};
    EXPECT_EQ(std::size(cases), test::shared_characters().size());  // every shared character
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        OpenOptions options;
        options.template_name = c.template_name;
        options.axes = c.axes;
        options.fit = false;  // the bounds placement; the fitted rigs are tested in test_fit_score.cpp
        const Scene scene = open_scene(test::shared_asset(c.file), options);
        const RigBuildOutput out = build_scene_rig(scene);
        const Rig& rig = out.result.rig;
        size_t pivots = 0;
        for (const Widget& w : scene.project.widgets.widgets) pivots += w.def.pivot_only;
        const size_t twist = std::string(c.template_name) == "biped" ? 4 : 0;
        EXPECT_EQ(rig.skeleton.joints.size(), scene.project.widgets.size() - pivots + twist);
        EXPECT_EQ(rig.modules.size(), std::string(c.template_name) == "biped" ? 9u : 10u);  // root, spine, neck, arms, hands, legs | + ears, tail
        EXPECT_FALSE(has_guide_errors(out.checks));
        RigState state;
        state.resize(rig);
        RigPose pose = rest_pose(rig);
        for (auto& ch : pose.channels) ch.rotate = {10.0f, -10.0f, 15.0f};
        evaluate(rig, pose, state);
        for (const glm::mat4& m : state.world)
            for (int k = 0; k < 4; ++k) ASSERT_TRUE(std::isfinite(m[3][k]) && std::isfinite(m[0][k]));
        // The rig is as tall as the character (joints span most of its height).
        EXPECT_GT(rig.height, 0.7f * scene.bounds.size().y);
    }
}

TEST(RigBuild, PickWalkReachesTheRootFromEveryControl) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const int root = b.rig.find_control("C_root_ctrl");
        for (size_t c = 0; c < b.rig.controls.size(); ++c) {
            int at = int(c), steps = 0;
            while (at != root && at >= 0 && steps < 100) {
                at = b.rig.controls[at].pick_parent;
                ++steps;
            }
            EXPECT_EQ(at, root) << sample << " " << b.rig.controls[c].name;
        }
        // Along a finger, Up goes to the previous joint's control.
        if (std::string(sample) == "biped") {
            EXPECT_EQ(b.rig.controls[b.rig.find_control("L_index2_ctrl")].pick_parent, b.rig.find_control("L_index1_ctrl"));
        }
    }
}

// A leg folded until the thigh makes more than a right angle with the hip-to-hock line: each IK
// bone's Y keeps pointing to the fold (the thigh's towards the lower bone, the lower bone's
// towards the hip) and the frames never flip 180 degrees about the bone (the plane itself turns fast, by up to
// 30 degrees a step, as the hock nears the hip).
TEST(RigBuild, IkFramesKeepToTheFoldPastARightAngle) {
    Built b = build("quadruped");
    const LimbRoles& r = b.rig.modules[module_index(b.rig, "L_hindLeg")].limb;
    const int hip = b.rig.deform_nodes[b.rig.skeleton.find("L_hip_jnt")];
    const int stifle = b.rig.deform_nodes[b.rig.skeleton.find("L_stifle_jnt")];
    b.pose.attributes[attr(b, "L_hindLegIk_ctrl", "hockSpring")] = 0.0f;  // the whole fold at the hip and stifle
    float widest = 0.0f;
    glm::vec3 last_z[2] = {glm::vec3(b.rig.nodes[hip].rest[2]), glm::vec3(b.rig.nodes[stifle].rest[2])};
    for (int step = 0; step <= 40; ++step) {
        b.pose.channels[r.ik_control].translate = glm::vec3(0.0f, 0.01f * float(step), 0.004f * float(step)) * b.h;
        evaluate(b.rig, b.pose, b.state);
        const glm::vec3 h = joint_pos(b, "L_hip_jnt"), s = joint_pos(b, "L_stifle_jnt"), k = joint_pos(b, "L_hock_jnt");
        widest = std::max(widest, glm::degrees(std::acos(glm::dot(glm::normalize(s - h), glm::normalize(k - h)))));
        const glm::mat4& fh = b.state.world[hip];
        const glm::mat4& fs = b.state.world[stifle];
        EXPECT_GT(glm::dot(glm::vec3(fh[1]), k - s), 0.0f) << "step " << step << ": the thigh's Y points away from the fold";
        EXPECT_GT(glm::dot(glm::vec3(fs[1]), h - s), 0.0f) << "step " << step << ": the lower bone's Y points away from the fold";
        int i = 0;
        for (const glm::mat4* f : {&fh, &fs}) {
            const glm::vec3 z = glm::vec3((*f)[2]);
            EXPECT_GT(glm::dot(z, last_z[i]), 0.5f) << "step " << step << ": a frame jumped";
            last_z[i++] = z;
        }
    }
    std::printf("the thigh's widest angle from the hip-hock line: %.1f deg\n", widest);
    EXPECT_GT(widest, 95.0f);  // the sweep passes the right angle
}
