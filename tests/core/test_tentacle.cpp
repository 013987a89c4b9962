// The tentacle module (core/rig/modules/tentacle): a biped with the tentacle part added under
// its chest (a left one and its mirrored right partner). The spline carries the chain to the
// tip control, wave and curl pose it, stretch off keeps every segment's length, it mirrors and
// it exports.
#include "core/project/scene.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/mirror_pose.h"
#include "core/skin/rig_binding.h"
#include "core/widgets/add_part.h"
#include "core/widgets/widget_template.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <cmath>
#include <cstdio>

using namespace rs;

namespace {

constexpr int kJoints = 8;

struct Tentacle {
    Scene scene;
    Rig rig;
    RigPose pose;
    RigState state;
    float h = 1.0f;

    explicit Tentacle(const WidgetTemplate& part = load_template(template_path("tentacle"))) {
        scene = open_scene(bundled_sample("biped"));
        add_part(scene.project.widgets, part, "C_chest_wdg", "", scene.bounds);
        rig = build_scene_rig(scene).result.rig;
        pose = rest_pose(rig);
        state.resize(rig);
        h = rig.height;
    }
    void eval() { evaluate(rig, pose, state); }
    int joint(const std::string& side, int k) const { return rig.skeleton.find(side + "_tentacle" + std::to_string(k) + "_jnt"); }
    glm::mat4 world(const std::string& side, int k) const { return state.world[size_t(rig.deform_nodes[size_t(joint(side, k))])]; }
    glm::vec3 pos(const std::string& side, int k) const { return glm::vec3(world(side, k)[3]); }
    ControlChannels& channels(const std::string& control) {
        const int c = rig.find_control(control);
        EXPECT_GE(c, 0) << control;
        return pose.channels[size_t(c)];
    }
    float& attr(const std::string& side, const std::string& name) {
        const int a = rig.find_attribute(rig.find_control(side + "_tentacleSettings_ctrl"), name);
        EXPECT_GE(a, 0) << name;
        return pose.attributes[size_t(a)];
    }
    glm::vec3 control_pos(const std::string& control) const {
        return glm::vec3(state.world[size_t(rig.controls[size_t(rig.find_control(control))].node)][3]);
    }
    float max_rest_error() const {
        float worst = 0.0f;
        for (const char* side : {"L", "R"})
            for (int k = 1; k <= kJoints; ++k) {
                const glm::mat4 a = world(side, k), b = rig.skeleton.joints[size_t(joint(side, k))].rest;
                for (int c = 0; c < 4; ++c) worst = std::max(worst, glm::length(glm::vec3(a[c]) - glm::vec3(b[c])));
            }
        return worst;
    }
    std::vector<float> segment_lengths(const std::string& side) const {
        std::vector<float> out;
        for (int k = 1; k < kJoints; ++k) out.push_back(glm::length(pos(side, k + 1) - pos(side, k)));
        return out;
    }
};

float degrees_between(const glm::vec3& a, const glm::vec3& b) {
    return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

}  // namespace

TEST(Tentacle, BuildsItsControlsAndAttributes) {
    Tentacle t;
    for (const char* side : {"L", "R"}) {
        SCOPED_TRACE(side);
        for (int k = 1; k <= kJoints; ++k) EXPECT_GE(t.joint(side, k), 0) << k;
        for (const char* c : {"_tentacleBase_ctrl", "_tentacleMid_ctrl", "_tentacleTip_ctrl", "_tentacleSettings_ctrl"})
            EXPECT_GE(t.rig.find_control(side + std::string(c)), 0) << c;
        for (int k = 1; k < kJoints; ++k) EXPECT_GE(t.rig.find_control(side + std::string("_tentacle") + std::to_string(k) + "Fk_ctrl"), 0);
        const int settings = t.rig.find_control(side + std::string("_tentacleSettings_ctrl"));
        for (const char* a : {"ikFk", "stretch", "curl", "wave", "phase"}) EXPECT_GE(t.rig.find_attribute(settings, a), 0) << a;
    }
    int tentacles = 0;
    for (const RigModule& m : t.rig.modules) tentacles += m.type == "tentacle";
    EXPECT_EQ(tentacles, 2);
    t.eval();
    EXPECT_LT(t.max_rest_error(), 1e-5f * t.h);  // every control zero: the skeleton's rest
}

// Moving the tip control moves the curve's end there, and the last joint follows it.
TEST(Tentacle, TipFollowsTheSplinesEnd) {
    Tentacle t;
    t.channels("L_tentacleTip_ctrl").translate = glm::vec3(0.05f, -0.08f, 0.03f) * t.h;
    t.channels("L_tentacleMid_ctrl").translate = glm::vec3(0.0f, 0.04f, 0.0f) * t.h;
    t.eval();
    const glm::vec3 end = t.control_pos("L_tentacleTip_ctrl");
    EXPECT_LT(glm::length(t.pos("L", kJoints) - end), 1e-4f * t.h);
    EXPECT_GT(glm::length(t.pos("L", kJoints) - glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", kJoints))].rest[3])), 0.05f * t.h);
    // The curve passes through the mid control: some joint is near it.
    float nearest = 1e9f;
    for (int k = 1; k <= kJoints; ++k) nearest = std::min(nearest, glm::length(t.pos("L", k) - t.control_pos("L_tentacleMid_ctrl")));
    EXPECT_LT(nearest, 0.05f * t.h);
}

TEST(Tentacle, WaveIsZeroAtRestAndPeriodicInPhase) {
    Tentacle t;
    t.attr("L", "phase") = 45.0f;
    t.attr("R", "phase") = -130.0f;
    t.eval();
    EXPECT_LT(t.max_rest_error(), 1e-6f);  // wave 0: no phase moves anything
    t.attr("L", "wave") = 30.0f;
    t.eval();
    float moved = 0.0f;
    for (int k = 1; k <= kJoints; ++k)
        moved = std::max(moved, glm::length(t.pos("L", k) - glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k))].rest[3])));
    EXPECT_GT(moved, 0.01f * t.h);
    std::vector<glm::mat4> at45;
    for (int k = 1; k <= kJoints; ++k) at45.push_back(t.world("L", k));
    t.attr("L", "phase") = 45.0f + 360.0f;
    t.eval();
    for (int k = 1; k <= kJoints; ++k)
        for (int c = 0; c < 4; ++c) EXPECT_LT(glm::length(glm::vec3(t.world("L", k)[c]) - glm::vec3(at45[size_t(k - 1)][c])), 1e-6f) << k;
    t.attr("L", "phase") = 45.0f + 90.0f;  // another phase is another pose (the wave travels)
    t.eval();
    float travelled = 0.0f;
    for (int k = 1; k <= kJoints; ++k) travelled = std::max(travelled, glm::length(t.pos("L", k) - glm::vec3(at45[size_t(k - 1)][3])));
    EXPECT_GT(travelled, 0.005f * t.h);
    // The wave keeps the segments' lengths.
    const std::vector<float> lengths = t.segment_lengths("L");
    for (int k = 1; k < kJoints; ++k) {
        const float rest = glm::length(glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k + 1))].rest[3]) -
                                       glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k))].rest[3]));
        EXPECT_NEAR(lengths[size_t(k - 1)], rest, 1e-5f * t.h);
    }
}

// Curl +90: every bone bends by 90 / 7 about its Z, the bones' rest Z axes are parallel in this
// straight chain, so the tip turns by the sum, 90 degrees.
TEST(Tentacle, CurlBendsTheChainByItsSum) {
    Tentacle t;
    const glm::vec3 rest_x = glm::normalize(glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", kJoints))].rest[0]));
    t.attr("L", "curl") = 90.0f;
    t.eval();
    const glm::vec3 x = glm::normalize(glm::vec3(t.world("L", kJoints)[0]));
    EXPECT_NEAR(degrees_between(rest_x, x), 90.0f, 0.01f);
    // About the chain's Z: the turn's axis is the base joint's Z.
    const glm::vec3 z = glm::normalize(glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", 1))].rest[2]));
    EXPECT_NEAR(glm::dot(glm::normalize(glm::cross(rest_x, x)), z), 1.0f, 1e-4f);
    t.attr("L", "curl") = -45.0f;
    t.eval();
    EXPECT_NEAR(degrees_between(rest_x, glm::normalize(glm::vec3(t.world("L", kJoints)[0]))), 45.0f, 0.01f);
}

// The tip control pulled well past the chain's reach along the chain: stretch off keeps every
// segment's length; stretch on reaches the control.
TEST(Tentacle, StretchOffKeepsLengthsStretchOnReaches) {
    Tentacle t;
    const glm::vec3 base(t.rig.skeleton.joints[size_t(t.joint("L", 1))].rest[3]);
    const glm::vec3 tip(t.rig.skeleton.joints[size_t(t.joint("L", kJoints))].rest[3]);
    const float reach = glm::length(tip - base);
    // In the tip control's frame: 60% of the chain's length further along the chain, and a bit aside.
    const glm::mat4 tip_rest = t.rig.nodes[size_t(t.rig.controls[size_t(t.rig.find_control("L_tentacleTip_ctrl"))].node)].rest;
    const glm::vec3 world_pull = glm::normalize(tip - base) * (0.6f * reach) + glm::vec3(0, 0.05f, 0) * t.h;
    t.channels("L_tentacleTip_ctrl").translate = glm::transpose(glm::mat3(tip_rest)) * world_pull;
    t.attr("L", "stretch") = 0.0f;
    std::vector<float> rest;
    t.eval();
    const float target_distance = glm::length(t.control_pos("L_tentacleTip_ctrl") - base);
    EXPECT_GT(target_distance, 1.5f * reach);
    RigState at_rest;
    at_rest.resize(t.rig);
    evaluate(t.rig, rest_pose(t.rig), at_rest);
    const std::vector<float> lengths = t.segment_lengths("L");
    for (int k = 1; k < kJoints; ++k) {
        const float r = glm::length(glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k + 1))].rest[3]) -
                                    glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k))].rest[3]));
        EXPECT_NEAR(lengths[size_t(k - 1)], r, 1e-6f) << "segment " << k;
    }
    EXPECT_GT(glm::length(t.pos("L", kJoints) - t.control_pos("L_tentacleTip_ctrl")), 0.3f * reach);  // short of it
    t.attr("L", "stretch") = 1.0f;
    t.eval();
    EXPECT_LT(glm::length(t.pos("L", kJoints) - t.control_pos("L_tentacleTip_ctrl")), 1e-4f * t.h);
    float total = 0.0f;
    for (float l : t.segment_lengths("L")) total += l;
    EXPECT_GT(total, 1.4f * reach);
}

// FK overlay: at ikFk 100 the FK circles drive the chain.
TEST(Tentacle, FkOverlayBendsTheChain) {
    Tentacle t;
    t.attr("L", "ikFk") = 100.0f;
    t.eval();
    EXPECT_LT(t.max_rest_error(), 1e-5f * t.h);
    t.channels("L_tentacle1Fk_ctrl").rotate = {0.0f, 0.0f, 30.0f};
    t.eval();
    const glm::vec3 rest_x = glm::normalize(glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", kJoints))].rest[0]));
    EXPECT_NEAR(degrees_between(rest_x, glm::normalize(glm::vec3(t.world("L", kJoints)[0]))), 30.0f, 0.01f);
}

TEST(Tentacle, Mirrors) {
    Tentacle t;
    t.channels("L_tentacleTip_ctrl").translate = glm::vec3(0.03f, -0.05f, 0.02f) * t.h;
    t.channels("L_tentacleTip_ctrl").rotate = {10.0f, -20.0f, 15.0f};
    t.channels("L_tentacleBase_ctrl").rotate = {5.0f, 12.0f, -8.0f};
    t.channels("L_tentacleMid_ctrl").translate = glm::vec3(0.01f, 0.03f, -0.02f) * t.h;
    t.channels("L_tentacle3Fk_ctrl").rotate = {4.0f, 6.0f, 9.0f};
    t.attr("L", "curl") = 40.0f;
    t.attr("L", "wave") = 25.0f;
    t.attr("L", "phase") = 60.0f;
    t.attr("L", "ikFk") = 30.0f;
    t.eval();
    std::vector<glm::mat4> left;
    for (int k = 1; k <= kJoints; ++k) left.push_back(t.world("L", k));
    const RigPose original = t.pose;
    t.pose = mirror_pose(t.rig, original);
    t.eval();
    const glm::mat3 m(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
    for (int k = 1; k <= kJoints; ++k) {
        SCOPED_TRACE(k);
        const glm::mat4 r = t.world("R", k), l = left[size_t(k - 1)];
        EXPECT_LT(glm::length(glm::vec3(r[3]) - m * glm::vec3(l[3])), 1e-4f * t.h);
        // Behaviour-mirrored frames: the right frame is -M times the left one.
        for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(glm::vec3(r[c]) + m * glm::vec3(l[c])), 1e-3f) << "axis " << c;
    }
    const RigPose twice = mirror_pose(t.rig, t.pose);
    for (size_t c = 0; c < twice.channels.size(); ++c) {
        EXPECT_LT(glm::length(twice.channels[c].translate - original.channels[c].translate), 1e-5f) << t.rig.controls[c].name;
        EXPECT_LT(glm::length(twice.channels[c].rotate - original.channels[c].rotate), 1e-3f) << t.rig.controls[c].name;
    }
    for (size_t a = 0; a < twice.attributes.size(); ++a) EXPECT_EQ(twice.attributes[a], original.attributes[a]);
}

// Longer than the spine's spline (16 joints at most): a 24-joint tentacle, curved at rest,
// rests exactly and reaches a pulled tip control with stretch on. With stretch off its curve
// nodes keep their lengths exactly, but joints off the single cubic hang from them at rest
// offsets, so a curved chain's segments keep their lengths to within 1% (0.3% here), not 1e-6
// as the straight bundled template's do.
TEST(Tentacle, AnyNumberOfJoints) {
    constexpr int n = 24;
    std::string widgets;
    for (int k = 1; k <= n; ++k) {
        const float a = 0.04f * float(k - 1);  // a gentle arc
        char line[256];
        std::snprintf(line, sizeof line, R"(%s{"name": "L_tentacle%d_wdg", "parent": "%s", "module": "L_tentacle", "position": [%.5f, %.5f, %.5f]})",
                      k > 1 ? ", " : "", k, k > 1 ? ("L_tentacle" + std::to_string(k - 1) + "_wdg").c_str() : "", 0.06 + 0.5 * std::sin(a),
                      -0.02 - 0.5 * (1.0 - std::cos(a)), 0.06 + 0.01 * float(k - 1));
        widgets += line;
    }
    const WidgetTemplate part = parse_template(R"({"name": "long", "kind": "part", "description": "24 joints", "attach": "C_chest_wdg",
        "modules": {"L_tentacle": "tentacle"}, "widgets": [)" + widgets + "]}", "long.json");
    Tentacle t(part);
    ASSERT_GE(t.joint("L", n), 0);
    evaluate(t.rig, t.pose, t.state);
    for (int k = 1; k <= n; ++k)
        EXPECT_LT(glm::length(glm::vec3(t.world("L", k)[3]) - glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k))].rest[3])), 1e-5f * t.h) << k;
    t.channels("L_tentacleTip_ctrl").translate = glm::vec3(0.2f, -0.1f, 0.05f) * t.h;
    t.eval();
    EXPECT_LT(glm::length(glm::vec3(t.world("L", n)[3]) - t.control_pos("L_tentacleTip_ctrl")), 1e-4f * t.h);
    t.attr("L", "stretch") = 0.0f;
    t.eval();
    for (int k = 1; k < n; ++k) {
        const float rest = glm::length(glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k + 1))].rest[3]) -
                                       glm::vec3(t.rig.skeleton.joints[size_t(t.joint("L", k))].rest[3]));
        EXPECT_NEAR(glm::length(t.pos("L", k + 1) - t.pos("L", k)), rest, 1e-2f * rest) << "segment " << k;
    }
}

// A biped with tentacles exports a valid glTF; the report counts each tentacle's custom steps
// by their labels (one solver: the curve; two constraints: the mid anchor and the overlay).
TEST(Tentacle, Exports) {
    Tentacle t;
    const Scene plain = open_scene(bundled_sample("biped"));
    const Rig plain_rig = build_scene_rig(plain).result.rig;
    t.attr("L", "wave") = 20.0f;
    t.attr("L", "curl") = 30.0f;
    t.channels("L_tentacleTip_ctrl").translate = glm::vec3(0.02f, -0.03f, 0.01f) * t.h;
    const SkinWeights weights = bind_skin(t.scene.mesh, t.rig.skeleton, {});
    const std::string out = test::temp_dir() + "/tentacle.glb";
    const ExportReport report = export_scene(t.scene, t.rig, t.pose, weights, {}, out);
    RS_EXPECT_VALID_GLTF(out);
    const ExportReport plain_report = export_scene(plain, plain_rig, rest_pose(plain_rig), bind_skin(plain.mesh, plain_rig.skeleton, {}), {},
                                                   test::temp_dir() + "/plain.glb");
    EXPECT_EQ(report.solvers, plain_report.solvers + 2);
    // Per tentacle: the anchor, 8 blends, the overlay and the settings follow.
    EXPECT_EQ(report.constraints, plain_report.constraints + 2 * (1 + kJoints + 1 + 1));
    EXPECT_EQ(report.controls, plain_report.controls + 2 * (4 + kJoints - 1));
    EXPECT_EQ(report.attributes, plain_report.attributes + 2 * 5);
}
