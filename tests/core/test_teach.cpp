// The teaching view's core (issue #14): every number an explanation shows is the rig's own (the
// stretch factor is the evaluated bones' scale, the arc length the spline's, the driven curve's
// marked point the joint's driven turn), the rig graph lists each node once in evaluation
// order, a control's path reaches exactly the joints that move when it is perturbed, and the
// mechanisms switched off change the pose as they should and never a saved project.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/teach/build_stages.h"
#include "core/teach/explain.h"
#include "core/teach/graph_svg.h"
#include "core/teach/rig_graph.h"
#include "core/teach/teach_switches.h"

#include "support/test_support.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>

using namespace rs;

namespace {

struct Built {
    Rig rig;
    RigPose pose;
    RigState state;
    float h = 1.0f;
};

Built build(const std::string& sample) {
    Built b;
    const Scene scene = open_scene(bundled_sample(sample));
    b.rig = build_scene_rig(scene).result.rig;
    b.pose = rest_pose(b.rig);
    b.state.resize(b.rig);
    b.h = b.rig.height;
    return b;
}

int control(const Built& b, const std::string& name) {
    const int c = b.rig.find_control(name);
    EXPECT_GE(c, 0) << name;
    return c;
}

float& attribute(Built& b, const std::string& control_name, const std::string& name) {
    const int a = b.rig.find_attribute(control(b, control_name), name);
    EXPECT_GE(a, 0) << control_name << "." << name;
    return b.pose.attributes[size_t(a)];
}

glm::vec3 joint(const Built& b, const std::string& name) {
    const int j = b.rig.skeleton.find(name);
    EXPECT_GE(j, 0) << name;
    return glm::vec3(joint_world(b.rig, b.state, j)[3]);
}

glm::vec3 rest_joint(const Built& b, const std::string& name) { return b.rig.skeleton.joints[size_t(b.rig.skeleton.find(name))].position(); }

glm::vec3 node_position(const Built& b, int node) { return glm::vec3(b.state.world[size_t(node)][3]); }

int control_of_kind(const Built& b, const std::string& kind) {
    for (size_t c = 0; c < b.rig.controls.size(); ++c)
        if (b.rig.controls[c].kind == kind) return int(c);
    ADD_FAILURE() << "no " << kind << " control";
    return -1;
}

}  // namespace

// ---- the numbers shown are the rig's own ---------------------------------------------------

TEST(TeachExplain, StretchFactorShownIsTheEvaluatedBonesScale) {
    Built b = build("biped");
    attribute(b, "L_armSettings_ctrl", "ikFk") = 100.0f;
    attribute(b, "L_armSettings_ctrl", "stretch") = 1.0f;
    const int ik = control(b, "L_armIk_ctrl");
    const float a0 = glm::length(rest_joint(b, "L_elbow_jnt") - rest_joint(b, "L_shoulder_jnt"));
    const float b0 = glm::length(rest_joint(b, "L_wrist_jnt") - rest_joint(b, "L_elbow_jnt"));
    for (const float reach : {-0.1f, 0.25f, 0.45f}) {  // bent, then twice past the chain's length
        b.pose.channels[size_t(ik)].translate = glm::vec3(reach, 0.03f, 0.05f) * b.h;
        evaluate(b.rig, b.pose, b.state);
        const Explanation e = explain_control(b.rig, b.pose, b.state, ik);
        ASSERT_EQ(e.two_bone.size(), 1u);
        const TwoBoneIkReadout& r = e.two_bone[0];
        const glm::vec3 s = joint(b, "L_shoulder_jnt"), m = joint(b, "L_elbow_jnt"), w = joint(b, "L_wrist_jnt");
        EXPECT_NEAR(r.a, a0, 1e-6f * b.h);
        EXPECT_NEAR(r.b, b0, 1e-6f * b.h);
        EXPECT_NEAR(r.c, a0 + b0, 1e-6f * b.h);
        EXPECT_NEAR(r.x, glm::length(glm::vec3(b.state.world[size_t(b.rig.controls[size_t(ik)].node)][3]) - s), 1e-6f * b.h);
        // The factor shown is the scale the deform bones have, both of them.
        EXPECT_NEAR(r.stretch, glm::length(m - s) / a0, 1e-6f) << reach;
        EXPECT_NEAR(r.stretch, glm::length(w - m) / b0, 1e-6f) << reach;
        EXPECT_NEAR(r.stretch, r.x <= r.c ? 1.0f : r.x / r.c, 1e-6f) << reach;
        EXPECT_LT(glm::length(r.mid - m), 1e-6f * b.h);
        EXPECT_LT(glm::length(r.root - s), 1e-6f * b.h);
        // The elbow is in the pole plane, on the pole vector's side.
        EXPECT_LT(std::fabs(glm::dot(m - s, r.pole_normal)), 1e-5f * b.h);
        if (r.x < 0.98f * r.c) {  // bent (a straight limb has its mid on the line)
            EXPECT_GT(glm::dot(m - s, r.pole_vector), 0.0f);
        }
        if (reach > 0.4f) {
            EXPECT_GT(r.stretch, 1.05f);
        }
        if (reach < 0.0f) {
            EXPECT_EQ(r.stretch, 1.0f);
        }
    }
}

TEST(TeachExplain, KneeLockPullIsWhereTheLockMovedTheKnee) {
    Built b = build("biped");
    const int ik = control(b, "L_legIk_ctrl");
    b.pose.channels[size_t(ik)].translate = glm::vec3(0.0f, 0.12f, 0.06f) * b.h;  // a raised foot: the knee bends
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 free_knee = joint(b, "L_knee_jnt");
    attribute(b, "L_legSettings_ctrl", "kneeLock") = 40.0f;
    evaluate(b.rig, b.pose, b.state);
    const Explanation e = explain_control(b.rig, b.pose, b.state, control(b, "L_legPole_ctrl"));
    ASSERT_EQ(e.two_bone.size(), 1u);
    const TwoBoneIkReadout& r = e.two_bone[0];
    EXPECT_NEAR(r.lock, 0.4f, 1e-6f);
    EXPECT_GT(glm::length(r.lock_pull), 0.01f * b.h);
    EXPECT_LT(glm::length(joint(b, "L_knee_jnt") - (free_knee + r.lock_pull)), 1e-5f * b.h);
    // 40% of the way from the free knee to the pole.
    EXPECT_LT(glm::length(r.lock_pull - 0.4f * (r.pole - free_knee)), 1e-5f * b.h);
}

TEST(TeachExplain, SplineArcLengthAndScaleAreTheSplines) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const int chest = control_of_kind(b, "chest");
        b.pose.channels[size_t(chest)].translate = glm::vec3(0.02f, 0.06f, -0.03f) * b.h;  // stretch the spine
        b.pose.channels[size_t(chest)].rotate = glm::vec3(10.0f, 0.0f, 15.0f);
        evaluate(b.rig, b.pose, b.state);
        const Explanation e = explain_control(b.rig, b.pose, b.state, chest);
        ASSERT_EQ(e.splines.size(), 1u) << sample;
        const SplineIkReadout& r = e.splines[0];
        const auto& step = std::get<SplineIkStep>(b.rig.steps[size_t(r.step)]);
        // The curve starts and ends on its controls.
        EXPECT_LT(glm::length(r.curve.p0 - node_position(b, step.start)), 1e-6f * b.h);
        EXPECT_LT(glm::length(r.curve.p3 - node_position(b, step.end)), 1e-6f * b.h);
        // Its arc length against a fine polyline of the same curve, and the scale the joints took.
        float polyline = 0.0f;
        for (int i = 0; i < 2000; ++i)
            polyline += glm::length(bezier_point(r.curve, float(i + 1) / 2000.0f) - bezier_point(r.curve, float(i) / 2000.0f));
        EXPECT_NEAR(r.arc_length, polyline, 1e-5f * b.h) << sample;
        EXPECT_GT(r.arc_length, r.rest_length * 1.01f) << sample;
        EXPECT_NEAR(r.scale, r.arc_length / r.rest_length, 1e-6f) << sample;
        ASSERT_EQ(int(r.joints.size()), step.count);
        float rest_total = 0.0f;
        for (int i = 0; i + 1 < step.count; ++i) rest_total += step.lengths[size_t(i)];
        EXPECT_NEAR(rest_total * r.scale, r.arc_length, 1e-5f * b.h) << sample;  // the chain spans the curve
        for (size_t i = 0; i < r.joints.size(); ++i) {
            EXPECT_LT(glm::length(node_position(b, r.joints[i]) - r.positions[i]), 1e-6f * b.h) << sample << " joint " << i;
            EXPECT_LT(glm::length(bezier_point(r.curve, r.params[i]) - r.positions[i]), 1e-5f * b.h) << sample << " joint " << i;
        }
        EXPECT_FLOAT_EQ(r.params.back(), 1.0f);
    }
}

TEST(TeachExplain, DrivenCurvesMarkedPointIsTheAttributesOutput) {
    struct Case { const char* sample; const char* control; const char* attribute; float value; size_t min_curves; };
    const Case cases[] = {{"biped", "L_hand_ctrl", "curl", 55.0f, 8}, {"biped", "L_hand_ctrl", "spread", -30.0f, 3},
                          {"biped", "L_legIk_ctrl", "footRoll", 42.0f, 3},   {"quadruped", "", "wave", 35.0f, 3},
                          {"quadruped", "", "curl", -25.0f, 3}};
    for (const Case& k : cases) {
        Built b = build(k.sample);
        int c = k.control[0] ? b.rig.find_control(k.control) : -1;
        if (c < 0)  // the tail's first control carries its curl and wave
            for (size_t i = 0; i < b.rig.controls.size() && c < 0; ++i)
                if (b.rig.controls[i].module == "C_tail" && b.rig.find_attribute(int(i), k.attribute) >= 0) c = int(i);
        ASSERT_GE(c, 0) << k.sample << " " << k.control;
        const int a = b.rig.find_attribute(c, k.attribute);
        ASSERT_GE(a, 0) << k.attribute;
        b.pose.attributes[size_t(a)] = k.value;
        evaluate(b.rig, b.pose, b.state);
        const Explanation e = explain_control(b.rig, b.pose, b.state, c);
        std::map<std::pair<int, int>, float> sums;  // per (node, axis): the turns this attribute drives
        size_t curves = 0;
        for (const DrivenReadout& r : e.driven) {
            if (r.attribute != a) continue;
            ++curves;
            EXPECT_EQ(r.input, k.value);
            EXPECT_NEAR(r.output, evaluate(std::get<DrivenStep>(b.rig.steps[size_t(r.step)]).curve, k.value), 1e-6f);
            sums[{r.node, r.axis}] += r.output;
            // The plot's samples run over the attribute's range, each on the curve.
            EXPECT_EQ(r.samples.front().x, b.rig.attributes[size_t(a)].min);
            EXPECT_EQ(r.samples.back().x, b.rig.attributes[size_t(a)].max);
        }
        EXPECT_GE(curves, k.min_curves) << k.sample << " " << k.attribute;
        bool any_turn = false;
        for (const auto& [key, sum] : sums) {
            // Only this attribute is off rest, so the joint's driven turn is exactly what the curves mark.
            EXPECT_NEAR(b.state.driven[size_t(key.first)][key.second], sum, 1e-6f) << b.rig.nodes[size_t(key.first)].name;
            any_turn = any_turn || std::fabs(sum) > 1.0f;
        }
        EXPECT_TRUE(any_turn) << k.sample << " " << k.attribute;
    }
}

TEST(TeachExplain, IkFkBlendShowsBothCandidatesAndItsWeight) {
    Built b = build("biped");
    attribute(b, "L_armSettings_ctrl", "ikFk") = 30.0f;
    b.pose.channels[size_t(control(b, "L_armIk_ctrl"))].translate = glm::vec3(-0.1f, 0.1f, 0.1f) * b.h;
    b.pose.channels[size_t(control(b, "L_elbowFk_ctrl"))].rotate = glm::vec3(0.0f, 0.0f, 40.0f);
    evaluate(b.rig, b.pose, b.state);
    const Explanation e = explain_control(b.rig, b.pose, b.state, control(b, "L_armSettings_ctrl"));
    int blends = 0;
    for (const BlendReadout& r : e.blends) {
        if (!r.ik_fk) continue;
        ++blends;
        EXPECT_NEAR(r.weight, 0.3f, 1e-6f);
        const glm::vec3 fk(r.candidate_world[0][3]), ik(r.candidate_world[1][3]);
        EXPECT_LT(glm::length(node_position(b, r.node) - glm::mix(fk, ik, 0.3f)), 1e-5f * b.h) << b.rig.nodes[size_t(r.node)].name;
    }
    EXPECT_EQ(blends, 3);  // shoulder, elbow, wrist
    // The FK orient switch is a space switch with its two spaces.
    bool space = false;
    for (const BlendReadout& r : e.blends) space = space || (!r.ik_fk && r.choice && r.count == 2);
    EXPECT_TRUE(space);
}

TEST(TeachExplain, EveryControlIsExplainedInThePapersTerms) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        evaluate(b.rig, b.pose, b.state);
        for (size_t c = 0; c < b.rig.controls.size(); ++c) {
            const Explanation e = explain_control(b.rig, b.pose, b.state, int(c));
            EXPECT_GT(e.text.size(), 40u) << b.rig.controls[c].name;
            for (const std::string& line : explanation_lines(b.rig, e)) EXPECT_EQ(line.find("nan"), std::string::npos) << line;
        }
        const auto text = [&](const std::string& name) { return explain_control(b.rig, b.pose, b.state, control(b, name)).text; };
        const std::string leg = std::string(sample) == "biped" ? "L_leg" : "L_hindLeg";
        EXPECT_NE(text(leg + "Ik_ctrl").find("Inverse kinematics (IK)"), std::string::npos);
        EXPECT_NE(text(leg + "Ik_ctrl").find("C = A + B"), std::string::npos);
        EXPECT_NE(text(leg + "Ik_ctrl").find("foot roll"), std::string::npos);
        EXPECT_NE(text(leg + "Pole_ctrl").find("Pole vector"), std::string::npos);
        EXPECT_NE(text(leg + "Settings_ctrl").find("IK/FK blend"), std::string::npos);
        EXPECT_NE(b.rig.controls[size_t(control_of_kind(b, "chest"))].name, "");
        EXPECT_NE(explain_control(b.rig, b.pose, b.state, control_of_kind(b, "chest")).text.find("Spline IK"), std::string::npos);
        EXPECT_NE(explain_control(b.rig, b.pose, b.state, control_of_kind(b, "head")).text.find("space switch"), std::string::npos);
    }
}

// ---- the rig graph --------------------------------------------------------------------------

TEST(TeachGraph, EveryNodeOnceInEvaluationOrder) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const RigGraph g = build_rig_graph(b.rig);
        ASSERT_EQ(g.order.size(), b.rig.nodes.size());
        std::set<int> seen(g.order.begin(), g.order.end());
        EXPECT_EQ(seen.size(), b.rig.nodes.size()) << sample << ": a node listed twice";
        // When each node is first computed, found by running the program step by step over
        // a state of NaN: a node stops being NaN at the step that writes it.
        RigState s;
        s.resize(b.rig);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        glm::mat4 poison;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) poison[c][r] = nan;
        std::fill(s.world.begin(), s.world.end(), poison);
        std::vector<int> first(b.rig.nodes.size(), -1);
        for (size_t i = 0; i < b.rig.steps.size(); ++i) {
            evaluate_steps(b.rig, b.pose, s, i, i + 1);
            for (size_t n = 0; n < first.size(); ++n)
                if (first[n] < 0 && !std::isnan(s.world[n][3][0])) first[n] = int(i);
        }
        for (size_t n = 0; n < first.size(); ++n) {
            EXPECT_GE(first[n], 0) << b.rig.nodes[n].name << " is never computed";
            EXPECT_EQ(g.writer[n], first[n]) << b.rig.nodes[n].name;
        }
        for (size_t k = 1; k < g.order.size(); ++k)
            EXPECT_LE(first[size_t(g.order[k - 1])], first[size_t(g.order[k])]) << "order at " << k;
        size_t total = 0;
        for (size_t layer = 0; layer < 4; ++layer) {
            total += g.by_layer[layer].size();
            for (size_t k = 0; k < g.by_layer[layer].size(); ++k) {
                EXPECT_EQ(size_t(b.rig.nodes[size_t(g.by_layer[layer][k])].layer), layer);
                if (k) {
                    EXPECT_LE(first[size_t(g.by_layer[layer][k - 1])], first[size_t(g.by_layer[layer][k])]);
                }
            }
        }
        EXPECT_EQ(total, b.rig.nodes.size());
        EXPECT_EQ(g.by_layer[size_t(Layer::Def)].size(), b.rig.skeleton.joints.size()) << sample;
        EXPECT_GT(g.by_layer[size_t(Layer::Mch)].size(), 20u);
        EXPECT_EQ(g.by_layer[size_t(Layer::Ctrl)].size(), b.rig.controls.size());
        const int ik_upper = b.rig.find_node("L_armIkUpper_mch");
        if (ik_upper >= 0) {
            EXPECT_NE(node_description(b.rig, g, ik_upper).find("two-bone IK"), std::string::npos);
        }
    }
}

namespace {

// The deform joints whose world transforms change (any bit) when the control's free channels
// move a little (a millimetre's worth of a 1.7 m character, a tenth of a degree: the path is
// where a control's motion goes from this pose, and a planted foot stays planted for a small
// move of the hips, not for a big one that stretches the leg out).
std::vector<int> joints_moved_by(Built& b, int c) {
    evaluate(b.rig, b.pose, b.state);
    std::vector<glm::mat4> before(b.rig.deform_nodes.size());
    for (size_t j = 0; j < before.size(); ++j) before[j] = joint_world(b.rig, b.state, int(j));
    ControlChannels& ch = b.pose.channels[size_t(c)];
    const ControlChannels kept = ch;
    if (b.rig.controls[size_t(c)].translate) ch.translate += glm::vec3(0.31f, 0.47f, -0.23f) * (1e-3f * b.h);
    if (b.rig.controls[size_t(c)].rotate) ch.rotate += glm::vec3(0.17f, -0.23f, 0.11f);
    evaluate(b.rig, b.pose, b.state);
    std::vector<int> moved;
    for (size_t j = 0; j < before.size(); ++j) {
        const glm::mat4 now = joint_world(b.rig, b.state, int(j));
        if (std::memcmp(&now, &before[j], sizeof(glm::mat4)) != 0) moved.push_back(int(j));
    }
    ch = kept;
    evaluate(b.rig, b.pose, b.state);
    return moved;
}

void expect_paths_exact(Built& b, const std::string& what) {
    evaluate(b.rig, b.pose, b.state);
    int nonempty = 0;
    for (size_t c = 0; c < b.rig.controls.size(); ++c) {
        const ControlPath path = control_path(b.rig, b.pose, b.state, int(c));
        const std::vector<int> moved = joints_moved_by(b, int(c));
        EXPECT_EQ(path.deform_joints, moved) << what << ": " << b.rig.controls[c].name;
        nonempty += moved.empty() ? 0 : 1;
    }
    EXPECT_GT(nonempty, int(b.rig.controls.size()) / 3) << what;  // FK controls of IK limbs move nothing
}

}  // namespace

TEST(TeachGraph, PathReachesExactlyTheJointsAPerturbedControlMoves) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        expect_paths_exact(b, std::string(sample) + " at rest");
        // Blends halfway (both sides live), other spaces chosen, the body turned (its pivot live).
        for (size_t a = 0; a < b.rig.attributes.size(); ++a) {
            const RigAttribute& attr = b.rig.attributes[a];
            if (attr.name == "ikFk") b.pose.attributes[a] = 50.0f;
            if (attr.unit == AttributeUnit::Choice) b.pose.attributes[a] = 1.0f;
        }
        b.pose.channels[size_t(control_of_kind(b, "body"))].rotate = glm::vec3(5.0f, 10.0f, 0.0f);
        expect_paths_exact(b, std::string(sample) + " posed");
    }
}

TEST(TeachGraph, FootPathIsTheLegOnly) {
    Built b = build("biped");
    evaluate(b.rig, b.pose, b.state);
    const ControlPath path = control_path(b.rig, b.pose, b.state, control(b, "L_legIk_ctrl"));
    std::set<std::string> names;
    for (int j : path.deform_joints) names.insert(b.rig.skeleton.joints[size_t(j)].name);
    EXPECT_EQ(names, (std::set<std::string>{"L_hip_jnt", "L_knee_jnt", "L_ankle_jnt", "L_ball_jnt", "L_toe_jnt"}));
}

// ---- mechanisms switched off for teaching ---------------------------------------------------

TEST(TeachSwitch, PoleOffTheElbowFallsBackToTheDefaultPlane) {
    Built b = build("biped");
    attribute(b, "L_armSettings_ctrl", "ikFk") = 100.0f;
    const int ik = control(b, "L_armIk_ctrl"), pole = control(b, "L_armPole_ctrl");
    b.pose.channels[size_t(ik)].translate = glm::vec3(-0.12f, 0.08f, 0.1f) * b.h;
    b.pose.channels[size_t(pole)].translate = glm::vec3(0.0f, 0.3f, 0.2f) * b.h;  // the pole swung up and forward
    TeachSwitches off;
    off.pole = false;
    const TeachEvaluation teach(b.rig, off);
    // The default plane: the rest arm's bend (the rest elbow off the shoulder-wrist line), and the target.
    const glm::vec3 s0 = rest_joint(b, "L_shoulder_jnt"), e0 = rest_joint(b, "L_elbow_jnt"), w0 = rest_joint(b, "L_wrist_jnt");
    const glm::vec3 line = glm::normalize(w0 - s0);
    const glm::vec3 bend = (e0 - s0) - line * glm::dot(e0 - s0, line);
    ASSERT_GT(glm::length(bend), 1e-3f * b.h);
    evaluate(b.rig, b.pose, b.state);
    const glm::vec3 s = joint(b, "L_shoulder_jnt"), target = joint(b, "L_wrist_jnt");
    const glm::vec3 n = glm::normalize(glm::cross(target - s, bend));
    const glm::vec3 with_pole = joint(b, "L_elbow_jnt");
    EXPECT_GT(std::fabs(glm::dot(with_pole - s, n)), 0.02f * b.h);  // the pole took it out of that plane
    evaluate(b.rig, b.pose, b.state, teach.options());
    const glm::vec3 e = joint(b, "L_elbow_jnt");
    EXPECT_LT(glm::length(joint(b, "L_wrist_jnt") - target), 1e-5f * b.h);  // the hand still reaches
    EXPECT_LT(std::fabs(glm::dot(e - s, n)), 1e-5f * b.h);                  // the elbow in the default plane
    EXPECT_GT(glm::dot(e - s, bend), 0.0f);                                 // on the rest bend's side
    // Moving the pole now changes nothing.
    b.pose.channels[size_t(pole)].translate = glm::vec3(0.2f, -0.3f, -0.1f) * b.h;
    evaluate(b.rig, b.pose, b.state, teach.options());
    EXPECT_EQ(joint(b, "L_elbow_jnt"), e);
    // The explanation says so and shows the default pole.
    const Explanation x = explain_control(b.rig, b.pose, b.state, ik, teach.options());
    ASSERT_EQ(x.two_bone.size(), 1u);
    EXPECT_FALSE(x.two_bone[0].pole_on);
    EXPECT_LT(std::fabs(glm::dot(x.two_bone[0].pole - s, n)), 1e-5f * b.h);
}

TEST(TeachSwitch, StretchOffKeepsTheRestLengths) {
    Built b = build("biped");
    attribute(b, "L_armSettings_ctrl", "ikFk") = 100.0f;
    attribute(b, "L_armSettings_ctrl", "stretch") = 1.0f;
    b.pose.channels[size_t(control(b, "L_armIk_ctrl"))].translate = glm::vec3(0.45f, 0.0f, 0.0f) * b.h;
    const int chest = control_of_kind(b, "chest");
    b.pose.channels[size_t(chest)].translate = glm::vec3(0.0f, 0.08f, 0.0f) * b.h;
    const float a0 = glm::length(rest_joint(b, "L_elbow_jnt") - rest_joint(b, "L_shoulder_jnt"));
    const float b0 = glm::length(rest_joint(b, "L_wrist_jnt") - rest_joint(b, "L_elbow_jnt"));
    evaluate(b.rig, b.pose, b.state);
    EXPECT_GT(glm::length(joint(b, "L_elbow_jnt") - joint(b, "L_shoulder_jnt")), a0 * 1.05f);  // stretched
    TeachSwitches off;
    off.stretch = false;
    const TeachEvaluation teach(b.rig, off);
    evaluate(b.rig, b.pose, b.state, teach.options());
    EXPECT_NEAR(glm::length(joint(b, "L_elbow_jnt") - joint(b, "L_shoulder_jnt")), a0, 1e-5f * b.h);
    EXPECT_NEAR(glm::length(joint(b, "L_wrist_jnt") - joint(b, "L_elbow_jnt")), b0, 1e-5f * b.h);
    const Explanation x = explain_control(b.rig, b.pose, b.state, control(b, "L_armIk_ctrl"), teach.options());
    EXPECT_EQ(x.two_bone[0].stretch, 1.0f);
    EXPECT_GT(x.two_bone[0].x, x.two_bone[0].c);
    // The spine keeps its rest segment lengths along the curve.
    const Explanation sp = explain_control(b.rig, b.pose, b.state, chest, teach.options());
    ASSERT_EQ(sp.splines.size(), 1u);
    EXPECT_EQ(sp.splines[0].scale, 1.0f);
    EXPECT_GT(sp.splines[0].arc_length, sp.splines[0].rest_length * 1.02f);
}

TEST(TeachSwitch, TwistFootRollAndSplineOff) {
    Built b = build("biped");
    // Twist joints: the wrist turned about the forearm; off, the twist joints turn with the elbow.
    b.pose.channels[size_t(control(b, "L_wristFk_ctrl"))].rotate = glm::vec3(60.0f, 0.0f, 0.0f);
    TeachSwitches off;
    off.twist = false;
    evaluate(b.rig, b.pose, b.state, TeachEvaluation(b.rig, off).options());
    const glm::mat3 elbow(joint_world(b.rig, b.state, b.rig.skeleton.find("L_elbow_jnt")));
    const glm::mat3 twist(joint_world(b.rig, b.state, b.rig.skeleton.find("L_forearmTwist2_jnt")));
    EXPECT_LT(glm::length(twist[1] - elbow[1]) + glm::length(twist[2] - elbow[2]), 1e-6f);
    evaluate(b.rig, b.pose, b.state);
    const glm::mat3 turned(joint_world(b.rig, b.state, b.rig.skeleton.find("L_forearmTwist2_jnt")));
    EXPECT_GT(glm::length(turned[1] - elbow[1]), 0.5f);  // on: two thirds of 60 degrees

    // Foot roll: off, a rolled foot is the unrolled one.
    Built f = build("biped");
    evaluate(f.rig, f.pose, f.state);
    const glm::vec3 ankle0 = joint(f, "L_ankle_jnt"), ball0 = joint(f, "L_ball_jnt");
    attribute(f, "L_legIk_ctrl", "footRoll") = 45.0f;
    TeachSwitches no_roll;
    no_roll.foot_roll = false;
    evaluate(f.rig, f.pose, f.state, TeachEvaluation(f.rig, no_roll).options());
    EXPECT_LT(glm::length(joint(f, "L_ankle_jnt") - ankle0) + glm::length(joint(f, "L_ball_jnt") - ball0), 1e-6f * f.h);
    evaluate(f.rig, f.pose, f.state);
    EXPECT_GT(joint(f, "L_ankle_jnt").y, ankle0.y + 0.01f * f.h);

    // Spline off: the spine rides the hips rigidly, whatever the chest does.
    Built s = build("biped");
    const int hips = control_of_kind(s, "hips"), chest = control_of_kind(s, "chest");
    s.pose.channels[size_t(chest)].translate = glm::vec3(0.05f, 0.05f, 0.0f) * s.h;
    s.pose.channels[size_t(hips)].rotate = glm::vec3(0.0f, 20.0f, 0.0f);
    TeachSwitches no_spline;
    no_spline.spline = false;
    evaluate(s.rig, s.pose, s.state, TeachEvaluation(s.rig, no_spline).options());
    const Explanation x = explain_control(s.rig, s.pose, s.state, chest);
    ASSERT_EQ(x.splines.size(), 1u);
    const auto& step = std::get<SplineIkStep>(s.rig.steps[size_t(x.splines[0].step)]);
    const glm::mat4 carry = s.state.world[size_t(step.start)] * glm::inverse(s.rig.nodes[size_t(step.start)].rest);
    for (int i = 0; i < step.count; ++i) {
        const int n = step.joints[size_t(i)];
        EXPECT_LT(glm::length(node_position(s, n) - glm::vec3(carry * s.rig.nodes[size_t(n)].rest[3])), 1e-5f * s.h);
    }
}

TEST(TeachSwitch, SwitchingOffNeverChangesASavedProject) {
    const std::string dir = test::temp_dir();
    const Scene scene = open_scene(bundled_sample("biped"));
    Project p = scene.project;
    Built b = build("biped");
    b.pose.channels[size_t(control(b, "L_legIk_ctrl"))].translate = glm::vec3(0.0f, 0.1f, 0.05f) * b.h;
    attribute(b, "L_legIk_ctrl", "footRoll") = 30.0f;
    p.pose = capture_pose(b.rig, b.pose);
    save_project(p, dir + "/before.rig.json");
    TeachSwitches all_off;
    all_off.pole = all_off.stretch = all_off.twist = all_off.foot_roll = all_off.spline = false;
    const TeachEvaluation teach(b.rig, all_off);
    evaluate(b.rig, b.pose, b.state, teach.options());
    (void)explain_control(b.rig, b.pose, b.state, control(b, "L_legIk_ctrl"), teach.options());
    p.pose = capture_pose(b.rig, b.pose);
    save_project(p, dir + "/after.rig.json");
    const std::string before = test::read_file(dir + "/before.rig.json"), after = test::read_file(dir + "/after.rig.json");
    EXPECT_GT(before.size(), 1000u);
    EXPECT_EQ(before, after);
}

// ---- build playback -------------------------------------------------------------------------

TEST(TeachBuildStages, EveryControlInOneStageInBuildOrderEachWithASentence) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const std::vector<BuildStage> stages = build_stages(b.rig);
        std::vector<std::string> names;
        for (const BuildStage& s : stages) names.push_back(s.name);
        const bool biped = std::string(sample) == "biped";
        // The biped has hands and no tail; the quadruped a tail and ears (chains) and no hands.
        const std::vector<std::string> expected =
            biped ? std::vector<std::string>{"Joints", "Spine", "Neck and head", "Arms", "Legs", "Hands", "Controls", "Skin weights"}
                  : std::vector<std::string>{"Joints", "Spine", "Neck and head", "Legs", "Tail and other chains", "Controls", "Skin weights"};
        EXPECT_EQ(names, expected) << sample;
        std::vector<int> seen(b.rig.controls.size(), 0);
        for (const BuildStage& s : stages) {
            EXPECT_GT(s.sentence.size(), 60u) << s.name;
            for (int c : s.controls) ++seen[size_t(c)];
        }
        for (size_t c = 0; c < seen.size(); ++c) EXPECT_EQ(seen[c], 1) << b.rig.controls[c].name;
        EXPECT_EQ(stages.front().joints.size(), b.rig.skeleton.joints.size());
        EXPECT_TRUE(stages.back().skin);
        // The arms' stage rigs the arm joints and only them.
        for (const BuildStage& s : stages)
            for (int j : s.joints)
                if (s.name == "Arms" || s.name == "Legs") {
                    const std::string& type = b.rig.skeleton.joints[size_t(j)].type;
                    EXPECT_TRUE(s.name == "Arms" ? type == "arm" : (type == "leg" || type == "frontLeg" || type == "hindLeg"))
                        << b.rig.skeleton.joints[size_t(j)].name << " in " << s.name;
                }
    }
}

// ---- the graph as SVG -----------------------------------------------------------------------

TEST(TeachGraph, SvgHasEveryNodeOnceInItsColumnAndThePathInGold) {
    Built b = build("biped");
    evaluate(b.rig, b.pose, b.state);
    const RigGraph g = build_rig_graph(b.rig);
    const ControlPath path = control_path(b.rig, b.pose, b.state, control(b, "L_legIk_ctrl"));
    const std::string svg = rig_graph_svg(b.rig, g, &path);
    const auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
    EXPECT_EQ(count("<g class=\"node"), b.rig.nodes.size());
    EXPECT_EQ(count("<g class=\"node path\""), path.nodes.size());
    for (const RigNode& n : b.rig.nodes) EXPECT_EQ(count(">" + n.name + "</text>"), 1u) << n.name;
    size_t edges = 0;
    for (const auto& in : g.inputs) edges += in.size();
    EXPECT_EQ(count("<line "), edges);
    EXPECT_GT(count("<line class=\"path\""), 10u);
    // The knee's box is in the DEF column (the third), below the hip's.
    const size_t knee = svg.find(">L_knee_jnt</text>"), hip = svg.find(">L_hip_jnt</text>");
    ASSERT_NE(knee, std::string::npos);
    const size_t rect = svg.rfind("<rect x=\"", knee);
    EXPECT_EQ(svg.substr(rect + 9, 5), "520.0");
    EXPECT_LT(hip, knee);
    // Saved atomically, and a folder that is not there is one error naming the file.
    const std::string file = test::temp_dir() + "/graph.svg";
    save_rig_graph_svg(b.rig, g, &path, file);
    EXPECT_EQ(test::read_file(file), svg);
    EXPECT_THROW(save_rig_graph_svg(b.rig, g, &path, "/nonexistent/dir/graph.svg"), std::exception);
}
