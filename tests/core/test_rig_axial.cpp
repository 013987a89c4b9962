// The axial modules: spine (spline IK with stretch, FK, IK/FK switch), neck and head (spline
// IK with twist, head spaces), hands (finger FK and driven poses), tail (FK with curl).
// Numbers, not "it ran".
#include "core/base/names.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/build_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/spline_ik.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

using namespace rs;

namespace {

struct Built {
    Rig rig;
    RigPose pose;
    RigState state;
    float h = 1.0f;

    void eval() { evaluate(rig, pose, state); }
    int control(const std::string& name) const {
        const int c = rig.find_control(name);
        EXPECT_GE(c, 0) << name;
        return c;
    }
    ControlChannels& channels(const std::string& name) { return pose.channels[control(name)]; }
    float& attr(const std::string& control_name, const std::string& name) {
        const int a = rig.find_attribute(control(control_name), name);
        EXPECT_GE(a, 0) << control_name << "." << name;
        return pose.attributes[a];
    }
    int node(const std::string& name) const {
        const int n = rig.find_node(name);
        EXPECT_GE(n, 0) << name;
        return n;
    }
    const glm::mat4& world(const std::string& node_name) const { return state.world[node(node_name)]; }
    int joint(const std::string& name) const {
        const int j = rig.skeleton.find(name);
        EXPECT_GE(j, 0) << name;
        return j;
    }
    glm::mat4 joint_world(const std::string& name) const { return rs::joint_world(rig, state, joint(name)); }
    glm::vec3 joint_pos(const std::string& name) const { return glm::vec3(joint_world(name)[3]); }
    glm::vec3 rest_pos(const std::string& name) const { return rig.skeleton.joints[joint(name)].position(); }
    // A translation of a control by `world_delta`, expressed in the control's rest frame.
    void move(const std::string& name, const glm::vec3& world_delta) {
        const glm::mat3 r(rig.nodes[rig.controls[control(name)].node].rest);
        channels(name).translate = glm::transpose(r) * world_delta;
    }
    void reset() { pose = rest_pose(rig); }
};

// The sample's widgets, each listed widget moved by its offset (fractions of the height).
Built build(const std::string& sample, const std::vector<std::pair<std::string, glm::vec3>>& moves = {},
            const BuildOptions& options = {}) {
    OpenOptions bounds_only;
    bounds_only.fit = false;  // offsets below are from the bounds placement of the template
    const Scene scene = open_scene(bundled_sample(sample), bounds_only);
    const WidgetSet defaults = default_widgets(scene);
    WidgetSet widgets = scene.project.widgets;
    const float height = scene.bounds.max.y - scene.bounds.min.y;
    for (const auto& [name, offset] : moves) {
        const int w = widgets.find(name);
        EXPECT_GE(w, 0) << name;
        widgets.widgets[w].position += offset * height;
    }
    Built b;
    b.rig = build_rig(widgets, &defaults, options).rig;
    b.pose = rest_pose(b.rig);
    b.state.resize(b.rig);
    b.h = b.rig.height;
    b.eval();
    return b;
}

const std::set<std::string> kAxial = {"C_spine", "C_neck", "L_hand", "R_hand", "C_tail"};

// The spline step whose start node is `start`.
const SplineIkStep& spline_step(const Rig& rig, int start) {
    for (const RigStep& s : rig.steps)
        if (const auto* sp = std::get_if<SplineIkStep>(&s); sp && sp->start == start) return *sp;
    throw std::runtime_error("no spline step");
}

// The posed curve, as the evaluation builds it from the handle nodes' world matrices.
CubicBezier posed_curve(const Built& b, const SplineIkStep& st) {
    const glm::mat4& a = b.state.world[st.start];
    const glm::mat4& e = b.state.world[st.end];
    const glm::vec3 p0(a[3]), p3(e[3]);
    const float chord = glm::length(p3 - p0);
    return {p0, p0 + glm::normalize(glm::vec3(a[0])) * (st.tangent * chord), p3 - glm::normalize(glm::vec3(e[0])) * (st.tangent * chord), p3};
}

// Nearest point of a curve (an independent dense search) and its arc length from p0.
struct OnCurve {
    float distance, arc;
};
OnCurve nearest(const CubicBezier& c, const glm::vec3& p) {
    constexpr int n = 20000;
    int best = 0;
    float bd = 1e30f;
    for (int i = 0; i <= n; ++i) {
        const float d = glm::length(bezier_point(c, float(i) / n) - p);
        if (d < bd) bd = d, best = i;
    }
    double arc = 0.0;
    glm::vec3 prev = c.p0;
    for (int i = 1; i <= best; ++i) {
        const glm::vec3 q = bezier_point(c, float(i) / n);
        arc += glm::length(q - prev);
        prev = q;
    }
    return {bd, float(arc)};
}

float chain_length(const std::vector<glm::vec3>& p) {
    float s = 0.0f;
    for (size_t i = 1; i < p.size(); ++i) s += glm::length(p[i] - p[i - 1]);
    return s;
}

std::vector<std::string> spine_joints(const std::string& sample) {
    if (sample == "biped") return {"C_hips_jnt", "C_spine1_jnt", "C_spine2_jnt", "C_spine3_jnt", "C_chest_jnt"};
    return {"C_pelvis_jnt", "C_spine1_jnt", "C_spine2_jnt", "C_spine3_jnt", "C_spine4_jnt", "C_chest_jnt"};
}

std::string hips_control(const std::string& sample) { return sample == "biped" ? "C_hips_ctrl" : "C_pelvis_ctrl"; }

std::string spline_node(const std::string& joint) {
    const auto p = parse_name(joint);
    return "C_spine" + p->part + "Spline_mch";
}

// The rotation taking the rest frame of a joint to its posed frame, in world space.
glm::quat world_delta(const Built& b, const std::string& joint) {
    const glm::mat3 rest(b.rig.skeleton.joints[b.joint(joint)].rest);
    return glm::normalize(glm::quat_cast(glm::mat3(b.joint_world(joint)) * glm::transpose(rest)));
}

float angle_deg(const glm::quat& q) { return glm::degrees(2.0f * std::acos(std::min(1.0f, std::abs(q.w)))); }

// The joint's rotation relative to its parent joint, compared with rest, in the joint's frame.
glm::quat local_delta(const Built& b, const std::string& joint) {
    const Joint& j = b.rig.skeleton.joints[b.joint(joint)];
    const glm::mat4 parent_world = rs::joint_world(b.rig, b.state, j.parent);
    const glm::mat4& parent_rest = b.rig.skeleton.joints[j.parent].rest;
    const glm::mat3 local = glm::mat3(glm::inverse(parent_world) * b.joint_world(joint));
    const glm::mat3 local_rest = glm::mat3(glm::inverse(parent_rest) * j.rest);
    return glm::normalize(glm::quat_cast(glm::transpose(local_rest) * local));
}

const char* kFingers[] = {"thumb", "index", "middle", "ring", "pinky"};

}  // namespace

TEST(RigAxial, ControlsNamesKindsAndShapes) {
    const Built b = build("biped");
    struct Expect {
        const char* name;
        const char* kind;
        ControlShape shape;
    };
    const Expect expect[] = {
        {"C_hips_ctrl", "hips", ControlShape::Box},       {"C_chest_ctrl", "chest", ControlShape::Box},
        {"C_spine1Fk_ctrl", "fk", ControlShape::Circle},  {"C_chestFk_ctrl", "fk", ControlShape::Circle},
        {"C_spineSettings_ctrl", "switch", ControlShape::Gear}, {"C_neck_ctrl", "fk", ControlShape::Circle},
        {"C_head_ctrl", "head", ControlShape::Circle},    {"C_jaw_ctrl", "fk", ControlShape::Circle},
        {"L_hand_ctrl", "switch", ControlShape::Gear},    {"R_hand_ctrl", "switch", ControlShape::Gear},
        {"L_index1_ctrl", "fk", ControlShape::Circle},    {"R_pinky3_ctrl", "fk", ControlShape::Circle},
        {"L_thumb1_ctrl", "fk", ControlShape::Circle},
    };
    for (const Expect& e : expect) {
        const int c = b.rig.find_control(e.name);
        ASSERT_GE(c, 0) << e.name;
        EXPECT_EQ(b.rig.controls[c].kind, e.kind) << e.name;
        EXPECT_EQ(b.rig.controls[c].shape, e.shape) << e.name;
    }
    // Tips have no controls; 15 finger controls per hand.
    for (const char* tip : {"L_indexTip_ctrl", "R_thumbTip_ctrl", "C_headEnd_ctrl", "C_jawEnd_ctrl"}) EXPECT_LT(b.rig.find_control(tip), 0) << tip;
    int left_fk = 0;
    for (const RigControl& c : b.rig.controls) left_fk += c.module == "L_hand" && c.kind == "fk";
    EXPECT_EQ(left_fk, 15);
    // The FK spine chains from the body; the hips and chest hang from the body directly.
    const int body = b.rig.find_node("C_body_ctrl");
    EXPECT_EQ(b.rig.nodes[b.node("C_spine1Fk_ctrl")].parent, body);
    EXPECT_EQ(b.rig.nodes[b.node("C_spine2Fk_ctrl")].parent, b.node("C_spine1Fk_ctrl"));
    EXPECT_EQ(b.rig.nodes[b.node("C_hips_ctrl")].parent, body);
    EXPECT_EQ(b.rig.nodes[b.node("C_chest_ctrl")].parent, body);
    // Pick-walk goes up the chains.
    EXPECT_EQ(b.rig.controls[b.control("L_index2_ctrl")].pick_parent, b.control("L_index1_ctrl"));
    EXPECT_EQ(b.rig.controls[b.control("C_head_ctrl")].pick_parent, b.control("C_neck_ctrl"));
    EXPECT_EQ(b.rig.controls[b.control("C_jaw_ctrl")].pick_parent, b.control("C_head_ctrl"));
    EXPECT_EQ(b.rig.controls[b.control("C_neck_ctrl")].pick_parent, b.control("C_chest_ctrl"));
    EXPECT_EQ(b.rig.controls[b.control("L_index1_ctrl")].pick_parent, b.control("L_hand_ctrl"));
    EXPECT_EQ(b.rig.controls[b.control("L_hand_ctrl")].pick_parent, b.control("L_wristFk_ctrl"));
    EXPECT_EQ(b.rig.controls[b.control("C_spine1Fk_ctrl")].pick_parent, b.control("C_body_ctrl"));

    const Built q = build("quadruped");
    EXPECT_EQ(q.rig.controls[q.control("C_pelvis_ctrl")].kind, "hips");
    EXPECT_EQ(q.rig.controls[q.control("C_spine4Fk_ctrl")].kind, "fk");
    EXPECT_EQ(q.rig.controls[q.control("C_tail1_ctrl")].kind, "fk");
    EXPECT_EQ(q.rig.controls[q.control("C_tail6_ctrl")].pick_parent, q.control("C_tail5_ctrl"));
    EXPECT_EQ(q.rig.controls[q.control("C_tail1_ctrl")].pick_parent, q.control("C_pelvis_ctrl"));
    EXPECT_LT(q.rig.find_control("C_tailTip_ctrl"), 0);
}

TEST(RigAxial, EveryJointHasADefNodeAndParentsComeFirst) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Built b = build(sample);
        for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j) {
            const Joint& joint = b.rig.skeleton.joints[j];
            if (!kAxial.count(joint.module)) continue;
            const int n = b.rig.deform_nodes[j];
            ASSERT_GE(n, 0) << joint.name;
            EXPECT_EQ(b.rig.nodes[n].layer, Layer::Def) << joint.name;
            EXPECT_EQ(b.rig.nodes[n].name, joint.name);
        }
        for (size_t n = 0; n < b.rig.nodes.size(); ++n) EXPECT_LT(b.rig.nodes[n].parent, int(n)) << b.rig.nodes[n].name;
    }
}

TEST(RigAxial, RestPoseIsTheSkeleton) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Built b = build(sample);
        for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j) {
            const glm::mat4& rest = b.rig.skeleton.joints[j].rest;
            const glm::mat4 w = rs::joint_world(b.rig, b.state, int(j));
            EXPECT_LT(glm::length(glm::vec3(w[3]) - glm::vec3(rest[3])), 1e-5f * b.h) << sample << " " << b.rig.skeleton.joints[j].name;
            for (int c = 0; c < 3; ++c)
                EXPECT_LT(glm::length(glm::vec3(w[c]) - glm::vec3(rest[c])), 1e-5f) << sample << " " << b.rig.skeleton.joints[j].name;
        }
    }
}

TEST(RigAxial, AttributesHaveNaturalRangesAndRestAtZero) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Built b = build(sample);
        int count = 0;
        for (const RigAttribute& a : b.rig.attributes) {
            if (!kAxial.count(b.rig.controls[a.control].module)) continue;
            ++count;
            const std::string what = b.rig.controls[a.control].name + "." + a.name;
            EXPECT_GE(a.default_value, a.min) << what;
            EXPECT_LE(a.default_value, a.max) << what;
            switch (a.unit) {
                case AttributeUnit::Degrees:
                    EXPECT_EQ(a.min, -180.0f) << what;
                    EXPECT_EQ(a.max, 180.0f) << what;
                    EXPECT_EQ(a.default_value, 0.0f) << what;
                    break;
                case AttributeUnit::Percent:
                    EXPECT_EQ(a.min, 0.0f) << what;
                    EXPECT_EQ(a.max, 100.0f) << what;
                    EXPECT_EQ(a.default_value, 0.0f) << what;
                    break;
                case AttributeUnit::Choice:
                    EXPECT_EQ(a.min, 0.0f) << what;
                    EXPECT_EQ(a.max, float(a.choices.size()) - 1.0f) << what;
                    EXPECT_EQ(a.default_value, 0.0f) << what;
                    break;
                case AttributeUnit::Toggle:  // on or off; either state leaves the rest pose alone
                    EXPECT_EQ(a.min, 0.0f) << what;
                    EXPECT_EQ(a.max, 1.0f) << what;
                    break;
                case AttributeUnit::Distance: break;
            }
        }
        EXPECT_GE(count, std::string(sample) == "biped" ? 2 + 3 + 1 + 22 : 2 + 3 + 1 + 2);
        // Toggling every toggle changes nothing at rest.
        Built t = build(sample);
        for (size_t i = 0; i < t.rig.attributes.size(); ++i)
            if (t.rig.attributes[i].unit == AttributeUnit::Toggle && kAxial.count(t.rig.controls[t.rig.attributes[i].control].module))
                t.pose.attributes[i] = 1.0f - t.pose.attributes[i];
        t.eval();
        for (size_t j = 0; j < t.rig.skeleton.joints.size(); ++j)
            EXPECT_LT(glm::length(glm::vec3(rs::joint_world(t.rig, t.state, int(j))[3]) - t.rig.skeleton.joints[j].position()), 1e-5f * t.h);
    }
    const Built b = build("biped");
    EXPECT_EQ(b.rig.attributes[b.rig.find_attribute(b.control("C_head_ctrl"), "headSpace")].choices,
              (std::vector<std::string>{"chest", "body", "world"}));
}

TEST(RigAxial, SpineStretchesByCurveLengthRatio) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const std::vector<std::string> joints = spine_joints(sample);
        const SplineIkStep& st = spline_step(b.rig, b.node("C_spineSplineStart_mch"));
        ASSERT_EQ(st.count, int(joints.size()));
        std::vector<glm::vec3> rest_def, rest_mch;
        std::vector<float> rest_arc;
        const CubicBezier rest = posed_curve(b, st);
        EXPECT_NEAR(bezier_length(rest), st.rest_length, 1e-5f * b.h);
        for (const std::string& j : joints) {
            rest_def.push_back(b.joint_pos(j));
            rest_mch.push_back(glm::vec3(b.world(spline_node(j))[3]));
            const OnCurve on = nearest(rest, rest_mch.back());
            EXPECT_LT(on.distance, 1e-4f * b.h) << j;
            rest_arc.push_back(on.arc);
        }

        // The chest control 10% of the height further along the spine (up for the biped,
        // forward for the quadruped), stretch on (the default).
        const glm::vec3 lift = 0.1f * b.h * glm::normalize(b.rest_pos(joints.back()) - b.rest_pos(joints.front()));
        b.move("C_chest_ctrl", lift);
        b.eval();
        const CubicBezier posed = posed_curve(b, st);
        const float S = bezier_length(posed) / st.rest_length;
        EXPECT_GT(S, 1.05f) << sample;
        std::vector<glm::vec3> def, mch;
        for (size_t i = 0; i < joints.size(); ++i) {
            def.push_back(b.joint_pos(joints[i]));
            mch.push_back(glm::vec3(b.world(spline_node(joints[i]))[3]));
            const OnCurve on = nearest(posed, mch.back());
            EXPECT_LT(on.distance, 1e-4f * b.h) << joints[i];           // on the curve
            EXPECT_NEAR(on.arc, S * rest_arc[i], 5e-4f * b.h) << joints[i];  // at S times its rest arc length
        }
        EXPECT_NEAR(chain_length(mch) / chain_length(rest_mch), S, 2e-3f) << sample;
        EXPECT_NEAR(chain_length(def) / chain_length(rest_def), S, 0.01f) << sample;
        // The chest joint sits on the chest control.
        EXPECT_LT(glm::length(def.back() - (rest_def.back() + lift)), 1e-4f * b.h) << sample;

        // Stretch off: every segment keeps its rest length along the curve.
        b.attr("C_spineSettings_ctrl", "stretch") = 0.0f;
        b.eval();
        const CubicBezier posed2 = posed_curve(b, st);
        std::vector<glm::vec3> def2;
        float prev_arc = 0.0f;
        for (size_t i = 0; i < joints.size(); ++i) {
            def2.push_back(b.joint_pos(joints[i]));
            const OnCurve on = nearest(posed2, glm::vec3(b.world(spline_node(joints[i]))[3]));
            EXPECT_LT(on.distance, 1e-4f * b.h) << joints[i];
            if (i > 0) {
                EXPECT_NEAR(on.arc - prev_arc, rest_arc[i] - rest_arc[i - 1], 5e-4f * b.h) << joints[i];
            }
            prev_arc = on.arc;
        }
        EXPECT_NEAR(chain_length(def2) / chain_length(rest_def), 1.0f, 0.01f) << sample;
        for (size_t i = 1; i < joints.size(); ++i)
            EXPECT_NEAR(glm::length(def2[i] - def2[i - 1]), glm::length(rest_def[i] - rest_def[i - 1]), 0.01f * b.h) << joints[i];
        // So the chest joint falls short of the raised chest control.
        EXPECT_GT(glm::length(def2.back() - (rest_def.back() + lift)), 0.05f * b.h);
    }
}

TEST(RigAxial, SpineJointsRideTheCurveWhenBent) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const std::vector<std::string> joints = spine_joints(sample);
        const SplineIkStep& st = spline_step(b.rig, b.node("C_spineSplineStart_mch"));
        const CubicBezier rest = posed_curve(b, st);
        float rest_gap = 0.0f;
        for (const std::string& j : joints) rest_gap = std::max(rest_gap, nearest(rest, b.rest_pos(j)).distance);
        EXPECT_LT(rest_gap, 0.02f * b.h) << sample;  // the fitted rest curve passes near the joints
        b.channels("C_chest_ctrl").rotate = {10.0f, 15.0f, 35.0f};
        b.channels(hips_control(sample)).rotate = {0.0f, -10.0f, -20.0f};
        b.move("C_chest_ctrl", {0.05f * b.h, -0.03f * b.h, 0.06f * b.h});
        b.eval();
        const CubicBezier posed = posed_curve(b, st);
        for (const std::string& j : joints) {
            EXPECT_LT(nearest(posed, glm::vec3(b.world(spline_node(j))[3])).distance, 1e-4f * b.h) << j;
            EXPECT_LT(nearest(posed, b.joint_pos(j)).distance, rest_gap + 0.01f * b.h) << j;
        }
        // The chest joint turns exactly with the chest control, the hips with the hips control.
        for (const auto& [joint, control] : {std::pair{joints.back(), std::string("C_chest_ctrl")}, std::pair{joints.front(), hips_control(sample)}}) {
            const glm::mat3 ctrl_motion = glm::mat3(b.world(control)) * glm::transpose(glm::mat3(b.rig.nodes[b.node(control)].rest));
            const glm::mat3 joint_motion = glm::mat3(b.joint_world(joint)) * glm::transpose(glm::mat3(b.rig.skeleton.joints[b.joint(joint)].rest));
            for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(ctrl_motion[c] - joint_motion[c]), 1e-5f) << joint;
        }
    }
}

TEST(RigAxial, ChestTwistSpreadsDownTheSpine) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const std::vector<std::string> joints = spine_joints(sample);
        b.channels("C_chest_ctrl").rotate = {60.0f, 0.0f, 0.0f};  // about the spine
        b.eval();
        float prev = -10.0f;
        for (size_t i = 1; i < joints.size(); ++i) {
            const float a = angle_deg(world_delta(b, joints[i]));
            EXPECT_GT(a, prev + 3.0f) << sample << " " << joints[i];
            prev = a;
        }
        EXPECT_NEAR(prev, 60.0f, 1e-2f) << sample;
        EXPECT_LT(angle_deg(world_delta(b, joints.front())), 1e-3f) << sample;
    }
}

TEST(RigAxial, HipsMoveWithoutTheChest) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const std::string hips = hips_control(sample);
        const glm::mat4 chest_ctrl = b.world("C_chest_ctrl");
        const glm::mat4 chest = b.joint_world("C_chest_jnt");
        const glm::vec3 hips_rest = b.joint_pos(spine_joints(sample).front());
        b.channels(hips).rotate = {15.0f, 20.0f, -30.0f};
        b.move(hips, {0.04f * b.h, -0.05f * b.h, 0.03f * b.h});
        b.eval();
        EXPECT_EQ(std::memcmp(&chest_ctrl, &b.world("C_chest_ctrl"), sizeof(glm::mat4)), 0);
        const glm::mat4 chest2 = b.joint_world("C_chest_jnt");
        for (int c = 0; c < 4; ++c) EXPECT_LT(glm::length(chest2[c] - chest[c]), 1e-5f * b.h) << sample;
        EXPECT_GT(glm::length(b.joint_pos(spine_joints(sample).front()) - hips_rest), 0.05f * b.h);
        // FK mode: the hips still move alone.
        b.attr("C_spineSettings_ctrl", "ikFk") = 100.0f;
        b.eval();
        const glm::mat4 chest3 = b.joint_world("C_chest_jnt");
        for (int c = 0; c < 4; ++c) EXPECT_LT(glm::length(chest3[c] - chest[c]), 1e-5f * b.h) << sample;
    }
}

TEST(RigAxial, SpineIkFkSwitchAndChestCarriesArmsAndNeck) {
    Built b = build("biped");
    b.channels("C_spine1Fk_ctrl").rotate = {0.0f, 0.0f, 30.0f};  // bend forward
    b.eval();
    EXPECT_LT(glm::length(b.joint_pos("C_chest_jnt") - b.rest_pos("C_chest_jnt")), 1e-5f * b.h);  // IK mode: FK ignored
    b.attr("C_spineSettings_ctrl", "ikFk") = 100.0f;
    b.eval();
    const glm::vec3 chest = b.joint_pos("C_chest_jnt");
    EXPECT_GT(chest.z - b.rest_pos("C_chest_jnt").z, 0.03f * b.h);  // positive Z bends forward
    // The arms and the neck hang from the chest joint.
    const glm::vec3 d = chest - b.rest_pos("C_chest_jnt");
    EXPECT_GT(glm::dot(b.joint_pos("L_clavicle_jnt") - b.rest_pos("L_clavicle_jnt"), d), 0.5f * glm::dot(d, d));
    EXPECT_GT(glm::dot(b.joint_pos("C_neck1_jnt") - b.rest_pos("C_neck1_jnt"), d), 0.5f * glm::dot(d, d));
    // Half way: between the two.
    b.attr("C_spineSettings_ctrl", "ikFk") = 50.0f;
    b.eval();
    EXPECT_NEAR(b.joint_pos("C_chest_jnt").z, 0.5f * (chest.z + b.rest_pos("C_chest_jnt").z), 0.01f * b.h);
}

TEST(RigAxial, NeckTwistSpreadsAlongTheNeck) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        std::vector<std::string> chain = {"C_neck1_jnt", "C_neck2_jnt"};
        if (std::string(sample) == "quadruped") chain.push_back("C_neck3_jnt");
        chain.push_back("C_head_jnt");
        const glm::vec3 axis = glm::normalize(b.rest_pos("C_head_jnt") - b.rest_pos(chain[chain.size() - 2]));
        const glm::vec3 head_end = b.rest_pos("C_headEnd_jnt");
        b.attr("C_neck_ctrl", "twist") = 90.0f;
        b.eval();
        float prev = -10.0f;
        for (const std::string& j : chain) {
            const float a = angle_deg(world_delta(b, j));
            EXPECT_GT(a, prev + 5.0f) << sample << " " << j;  // progressively
            prev = a;
        }
        EXPECT_LT(angle_deg(world_delta(b, chain.front())), 1.0f) << sample;
        const glm::quat head = world_delta(b, "C_head_jnt");
        EXPECT_NEAR(angle_deg(head), 90.0f, 0.5f) << sample;
        const glm::quat end = world_delta(b, "C_headEnd_jnt");
        EXPECT_NEAR(angle_deg(end), 90.0f, 0.5f) << sample;
        // About the neck's axis (its last bone), positive: right-handed about the neck.
        const glm::vec3 v(end.x, end.y, end.z);
        EXPECT_GT(glm::dot(glm::normalize(v), axis), 0.999f) << sample;
        // The head end swings about the neck axis through the head: it stays at its height along the axis.
        const glm::vec3 head_pos = b.joint_pos("C_head_jnt");
        EXPECT_NEAR(glm::dot(b.joint_pos("C_headEnd_jnt") - head_pos, axis), glm::dot(head_end - b.rest_pos("C_head_jnt"), axis), 1e-4f * b.h);
    }
}

TEST(RigAxial, HeadSpaceWorldKeepsOrientation) {
    Built b = build("biped");
    const glm::mat3 rest(b.rig.skeleton.joints[b.joint("C_head_jnt")].rest);
    const float space_world = 2.0f, space_chest = 0.0f, space_body = 1.0f;
    b.channels("C_body_ctrl").rotate = {10.0f, 40.0f, 5.0f};
    b.attr("C_head_ctrl", "headSpace") = space_world;
    b.eval();
    glm::mat3 head(b.joint_world("C_head_jnt"));
    for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(head[c] - rest[c]), 1e-5f);
    // ... while the head stays on the neck.
    EXPECT_GT(glm::length(b.joint_pos("C_head_jnt") - b.rest_pos("C_head_jnt")), 0.01f * b.h);

    b.attr("C_head_ctrl", "headSpace") = space_chest;
    b.eval();
    head = glm::mat3(b.joint_world("C_head_jnt"));
    const glm::mat3 body_motion = glm::mat3(b.world("C_body_ctrl")) * glm::transpose(glm::mat3(b.rig.nodes[b.node("C_body_ctrl")].rest));
    for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(head[c] - body_motion * rest[c]), 1e-5f);

    // Turning the chest: "chest" follows it, "body" does not.
    b.reset();
    b.channels("C_chest_ctrl").rotate = {30.0f, 0.0f, 20.0f};
    b.eval();
    const glm::quat chest_turn = world_delta(b, "C_chest_jnt");
    EXPECT_NEAR(angle_deg(world_delta(b, "C_head_jnt") * glm::inverse(chest_turn)), 0.0f, 0.05f);
    b.attr("C_head_ctrl", "headSpace") = space_body;
    b.eval();
    EXPECT_NEAR(angle_deg(world_delta(b, "C_head_jnt")), 0.0f, 0.05f);
    // The neck base follows the chest unless followChest is off.
    b.attr("C_head_ctrl", "headSpace") = space_chest;
    b.eval();
    EXPECT_GT(glm::length(b.joint_pos("C_neck1_jnt") - b.rest_pos("C_neck1_jnt")), 0.01f * b.h);
    b.attr("C_neck_ctrl", "followChest") = 0.0f;
    b.eval();
    EXPECT_LT(glm::length(b.joint_pos("C_neck1_jnt") - b.rest_pos("C_neck1_jnt")), 1e-5f * b.h);
}

TEST(RigAxial, FingerCurlMirrorsAcrossHands) {
    Built b = build("biped");
    b.attr("L_hand_ctrl", "curl") = 90.0f;
    b.attr("R_hand_ctrl", "curl") = 90.0f;
    b.eval();
    for (const char* f : kFingers) {
        for (const char* k : {"1", "2", "3", "Tip"}) {
            const std::string part = std::string(f) + k;
            const glm::vec3 l = b.joint_pos("L_" + part + "_jnt"), r = b.joint_pos("R_" + part + "_jnt");
            EXPECT_LT(std::abs(l.x + r.x), 1e-5f) << part;
            EXPECT_LT(std::abs(l.y - r.y), 1e-5f) << part;
            EXPECT_LT(std::abs(l.z - r.z), 1e-5f) << part;
        }
        if (std::string(f) == "thumb") continue;
        // Every joint bends positively about its own Z (towards the palm), on both hands.
        for (const char* side : {"L_", "R_"})
            for (const char* k : {"1", "2", "3"}) {
                const glm::quat q = local_delta(b, side + std::string(f) + k + "_jnt");
                EXPECT_GT(angle_deg(q), 60.0f) << side << f << k;
                EXPECT_GT(q.z * q.w, 0.0f) << side << f << k;
                EXPECT_LT(std::abs(q.x) + std::abs(q.y), 1e-3f) << side << f << k;
            }
        // A fist: the fingertip comes back near the knuckle.
        const std::string tip = "L_" + std::string(f) + "Tip_jnt", base = "L_" + std::string(f) + "1_jnt";
        EXPECT_LT(glm::length(b.joint_pos(tip) - b.joint_pos(base)), 0.6f * glm::length(b.rest_pos(tip) - b.rest_pos(base))) << f;
    }
    // The thumb's curl is its own attribute.
    for (const char* k : {"1", "2", "3"}) EXPECT_LT(angle_deg(local_delta(b, std::string("L_thumb") + k + "_jnt")), 1e-3f);

    // Every hand attribute at once, the same numbers on both hands: mirror images.
    const std::pair<const char*, float> values[] = {{"curl", 40}, {"scrunch", 25}, {"relax", 30}, {"cup", 50}, {"spread", 60},
                                                    {"midSpread", -30}, {"thumbCurl", 70}, {"thumbScrunch", 20},
                                                    {"thumbSpread", 45}, {"twist", 20}, {"lean", -35}};
    for (const auto& [name, v] : values) b.attr("L_hand_ctrl", name) = b.attr("R_hand_ctrl", name) = v;
    b.channels("L_middle2_ctrl").rotate = b.channels("R_middle2_ctrl").rotate = {5.0f, 10.0f, 20.0f};
    b.eval();
    for (const char* f : kFingers)
        for (const char* k : {"1", "2", "3", "Tip"}) {
            const std::string part = std::string(f) + k;
            const glm::vec3 l = b.joint_pos("L_" + part + "_jnt"), r = b.joint_pos("R_" + part + "_jnt");
            EXPECT_LT(std::abs(l.x + r.x), 1e-5f) << part;
            EXPECT_LT(std::abs(l.y - r.y), 1e-5f) << part;
            EXPECT_LT(std::abs(l.z - r.z), 1e-5f) << part;
        }
}

TEST(RigAxial, HandPosesMoveTheRightFingers) {
    Built b = build("biped");
    const float rest_gap = glm::length(b.rest_pos("L_indexTip_jnt") - b.rest_pos("L_pinkyTip_jnt"));
    b.attr("L_hand_ctrl", "spread") = 90.0f;
    b.eval();
    EXPECT_GT(glm::length(b.joint_pos("L_indexTip_jnt") - b.joint_pos("L_pinkyTip_jnt")), rest_gap * 1.3f);
    b.attr("L_hand_ctrl", "spread") = -90.0f;
    b.eval();
    EXPECT_LT(glm::length(b.joint_pos("L_indexTip_jnt") - b.joint_pos("L_pinkyTip_jnt")), rest_gap * 0.95f);

    // Scrunch: the first joint back, the others forward.
    b.reset();
    b.attr("L_hand_ctrl", "scrunch") = 90.0f;
    b.eval();
    EXPECT_LT(local_delta(b, "L_index1_jnt").z, 0.0f);
    EXPECT_GT(local_delta(b, "L_index2_jnt").z, 0.0f);
    EXPECT_GT(local_delta(b, "L_index3_jnt").z, 0.0f);

    // Relax: a graduated curl, the pinky most.
    b.reset();
    b.attr("L_hand_ctrl", "relax") = 90.0f;
    b.eval();
    float prev = 0.0f;
    for (const char* f : {"index", "middle", "ring", "pinky"}) {
        const float a = angle_deg(local_delta(b, "L_" + std::string(f) + "2_jnt"));
        EXPECT_GT(a, prev + 1.0f) << f;
        prev = a;
    }

    // Cup: the pinky's knuckle rolls towards the palm (where curling takes the fingers), the
    // ring's half as much, the index not at all.
    b.reset();
    b.attr("L_hand_ctrl", "curl") = 30.0f;
    b.eval();
    const glm::vec3 palm = glm::normalize(b.joint_pos("L_pinkyTip_jnt") - b.rest_pos("L_pinkyTip_jnt"));
    b.reset();
    b.attr("L_hand_ctrl", "cup") = 90.0f;
    b.eval();
    const float pinky = glm::dot(b.joint_pos("L_pinky1_jnt") - b.rest_pos("L_pinky1_jnt"), palm);
    const float ring = glm::dot(b.joint_pos("L_ring1_jnt") - b.rest_pos("L_ring1_jnt"), palm);
    EXPECT_GT(pinky, 0.003f * b.h);
    EXPECT_GT(ring, 0.0f);
    EXPECT_GT(pinky, ring);
    EXPECT_LT(glm::length(b.joint_pos("L_index1_jnt") - b.rest_pos("L_index1_jnt")), 1e-6f * b.h);

    // Thumb spread: away from the index finger.
    b.reset();
    const float thumb_gap = glm::length(b.rest_pos("L_thumbTip_jnt") - b.rest_pos("L_index1_jnt"));
    b.attr("L_hand_ctrl", "thumbSpread") = 90.0f;
    b.eval();
    EXPECT_GT(glm::length(b.joint_pos("L_thumbTip_jnt") - b.joint_pos("L_index1_jnt")), thumb_gap * 1.05f);
    // Twist about the finger's length, lean about its Y, both on the first joints.
    b.reset();
    b.attr("L_hand_ctrl", "twist") = 90.0f;
    b.attr("L_hand_ctrl", "lean") = 90.0f;
    b.eval();
    const glm::quat q = local_delta(b, "L_middle1_jnt");
    EXPECT_NEAR(std::abs(glm::degrees(2.0f * std::atan2(q.x, q.w))), 30.0f, 2.0f);
    EXPECT_GT(std::abs(q.y), 0.2f);
    EXPECT_LT(angle_deg(local_delta(b, "L_middle2_jnt")), 1e-3f);
    // The animator's FK channels still work on top of the driven pose.
    b.reset();
    b.attr("L_hand_ctrl", "curl") = 45.0f;
    b.eval();
    const glm::vec3 curled = b.joint_pos("L_indexTip_jnt");
    b.channels("L_index3_ctrl").rotate = {0.0f, 0.0f, 20.0f};
    b.eval();
    EXPECT_GT(glm::length(b.joint_pos("L_indexTip_jnt") - curled), 1e-4f * b.h);
}

TEST(RigAxial, TailCurlLiftsTheTip) {
    Built b = build("quadruped");
    const glm::vec3 tip = b.rest_pos("C_tailTip_jnt");
    b.attr("C_tail1_ctrl", "curl") = 90.0f;
    b.eval();
    const glm::vec3 up = b.joint_pos("C_tailTip_jnt");
    EXPECT_GT(up.y - tip.y, 0.02f * b.h);
    EXPECT_NEAR(up.x, tip.x, 1e-5f * b.h);  // straight up, no side motion
    // Each joint bends by curl / n about its Z.
    for (int i = 2; i <= 6; ++i) {
        const glm::quat q = local_delta(b, "C_tail" + std::to_string(i) + "_jnt");
        EXPECT_NEAR(glm::degrees(2.0f * std::atan2(q.z, q.w)), 15.0f, 1e-3f) << i;
    }
    b.attr("C_tail1_ctrl", "curl") = -90.0f;
    b.eval();
    EXPECT_LT(b.joint_pos("C_tailTip_jnt").y - tip.y, -0.02f * b.h);
    // Wave: side to side (about Y), an S along the tail with the tip back in line.
    b.reset();
    b.attr("C_tail1_ctrl", "wave") = 30.0f;
    b.eval();
    float lo = 0.0f, hi = 0.0f, side = 0.0f, vertical = 0.0f;
    for (int i = 2; i <= 6; ++i) {
        const std::string j = "C_tail" + std::to_string(i) + "_jnt";
        const float dx = b.joint_pos(j).x - b.rest_pos(j).x;
        lo = std::min(lo, dx);
        hi = std::max(hi, dx);
        side += std::abs(dx);
        vertical += std::abs(b.joint_pos(j).y - b.rest_pos(j).y);
    }
    EXPECT_GT(side, 2.0f * vertical);  // sideways (the rest tail arches up, so not purely)
    EXPECT_GT(hi, 0.01f * b.h);
    EXPECT_LT(lo, -0.01f * b.h);
    EXPECT_LT(std::abs(b.joint_pos("C_tailTip_jnt").x - tip.x), 0.3f * std::max(hi, -lo));
}

TEST(RigAxial, EvaluationIsBitIdentical) {
    for (const char* sample : {"biped", "quadruped"}) {
        Built b = build(sample);
        const std::string hips = hips_control(sample);
        b.channels(hips).rotate = {5.0f, -10.0f, 12.0f};
        b.move("C_chest_ctrl", {0.02f * b.h, 0.05f * b.h, -0.01f * b.h});
        b.channels("C_head_ctrl").rotate = {20.0f, 5.0f, -15.0f};
        b.attr("C_neck_ctrl", "twist") = 33.0f;
        b.attr("C_head_ctrl", "headSpace") = 2.0f;
        b.attr("C_spineSettings_ctrl", "ikFk") = 37.0f;
        if (std::string(sample) == "biped") {
            b.attr("L_hand_ctrl", "curl") = 47.0f;
            b.attr("R_hand_ctrl", "spread") = -22.0f;
        } else {
            b.attr("C_tail1_ctrl", "curl") = 60.0f;
            b.attr("C_tail1_ctrl", "wave") = 25.0f;
        }
        b.eval();
        const std::vector<glm::mat4> first = b.state.world;
        b.eval();
        ASSERT_EQ(first.size(), b.state.world.size());
        EXPECT_EQ(std::memcmp(first.data(), b.state.world.data(), first.size() * sizeof(glm::mat4)), 0) << sample;
        RigState fresh;
        fresh.resize(b.rig);
        evaluate(b.rig, b.pose, fresh);
        EXPECT_EQ(std::memcmp(first.data(), fresh.world.data(), first.size() * sizeof(glm::mat4)), 0) << sample;
        for (const glm::mat4& m : first)
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(m[c][r]));
    }
}

TEST(RigAxial, CurvedGuidesAndRemovedModules) {
    // A spine bowed back and a neck bent forward: the joints are off any single cubic, yet the
    // rest pose is the skeleton's and the joints ride the curve.
    Built b = build("biped", {{"C_spine1_wdg", {0, 0, -0.01f}}, {"C_spine2_wdg", {0, 0, -0.03f}}, {"C_spine3_wdg", {0, 0, -0.015f}},
                              {"C_neck2_wdg", {0, 0, 0.015f}}});
    for (size_t j = 0; j < b.rig.skeleton.joints.size(); ++j)
        EXPECT_LT(glm::length(glm::vec3(rs::joint_world(b.rig, b.state, int(j))[3]) - b.rig.skeleton.joints[j].position()), 1e-5f * b.h)
            << b.rig.skeleton.joints[j].name;
    const std::vector<std::string> joints = spine_joints("biped");
    const SplineIkStep& st = spline_step(b.rig, b.node("C_spineSplineStart_mch"));
    float gap = 0.0f;
    std::vector<glm::vec3> rest_def;
    for (const std::string& j : joints) {
        gap = std::max(gap, nearest(posed_curve(b, st), b.rest_pos(j)).distance);
        rest_def.push_back(b.rest_pos(j));
    }
    EXPECT_LT(gap, 0.01f * b.h);  // one cubic fits a 3%-of-height bow to within 1%
    b.move("C_chest_ctrl", {0.0f, 0.1f * b.h, 0.0f});
    b.eval();
    const float S = bezier_length(posed_curve(b, st)) / st.rest_length;
    std::vector<glm::vec3> def;
    for (const std::string& j : joints) def.push_back(b.joint_pos(j));
    EXPECT_GT(S, 1.1f);
    EXPECT_NEAR(chain_length(def) / chain_length(rest_def), S, 0.01f * S);  // the offsets off the curve do not scale

    // Without the spine, the neck, arms and hands still build on the joints left at rest.
    BuildOptions options;
    options.removed_modules = {"C_spine", "L_arm"};
    Built r = build("biped", {}, options);
    EXPECT_LT(r.rig.find_control("C_hips_ctrl"), 0);
    EXPECT_GE(r.rig.find_control("C_head_ctrl"), 0);
    EXPECT_GE(r.rig.find_control("L_index1_ctrl"), 0);
    r.attr("L_hand_ctrl", "curl") = 90.0f;
    r.attr("C_neck_ctrl", "twist") = 45.0f;
    r.eval();
    EXPECT_GT(glm::length(r.joint_pos("L_indexTip_jnt") - r.rest_pos("L_indexTip_jnt")), 0.01f * r.h);
    EXPECT_LT(glm::length(r.joint_pos("C_neck1_jnt") - r.rest_pos("C_neck1_jnt")), 1e-5f * r.h);
    for (const glm::mat4& m : r.state.world)
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) ASSERT_TRUE(std::isfinite(m[c][k]));
}
