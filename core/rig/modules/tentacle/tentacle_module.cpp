#include "core/rig/modules/tentacle/tentacle_module.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/modules/chain/chain_module.h"
#include "core/rig/modules/tentacle/tentacle_steps.h"
#include "core/rig/rig_builder.h"
#include "core/rig/spline_ik.h"

#include <cctype>

namespace rs {

namespace {

constexpr float kTangent = 0.33f;  // handle length, a fraction of the chord: a third, as the spine's straight chains

// "tentacle1" -> "tentacle", "extra_tentacle1" -> "extra_tentacle": the chain's name.
std::string chain_part(const std::string& joint) {
    std::string part = name_part(joint);
    while (!part.empty() && std::isdigit(static_cast<unsigned char>(part.back()))) part.pop_back();
    return part.empty() ? "tentacle" : part;
}

struct TentacleBuild {
    RigBuilder& b;
    ModuleContext& ctx;
    const std::string& module;
    const std::string& type;
    std::vector<int> joints;  // the chain, base to tip
    Side side = Side::Center;
    float sign = 1.0f;
    std::string part{};
    int base = -1, mid = -1, tip = -1, settings = -1;  // control nodes (settings: the control)
    int ikfk = -1, stretch = -1, curl = -1, wave = -1, phase = -1;

    int n() const { return int(joints.size()); }
    std::string mch(const std::string& what) const { return std::string(side_name(side)) + "_" + what + "_mch"; }
    const Joint& J(int i) const { return ctx.skeleton.joints[size_t(joints[size_t(i)])]; }

    int control(const std::string& suffix, const std::string& kind, ControlShape shape, int parent, const glm::mat4& rest,
                float size, bool rotate, int pick) {
        ControlSpec s;
        s.name = make_name(side, part + suffix, NodeKind::Control);
        s.kind = kind;
        s.shape = shape;
        s.size = ctx.size(size);
        s.translate = true;
        s.rotate = rotate;
        s.order = RotateOrder::ZXY;  // side swing (Y) last, as the tail's
        s.pick_parent = pick;
        return b.add_control(module, side, parent, rest, s);
    }

    // Base and tip boxes (the curve's ends; the tip, and the whole chain, ride the base), the
    // mid control on an anchor that keeps it on the curve, and the settings gear.
    void make_controls() {
        const int base_c = control("Base", "ik", ControlShape::Box, ctx.parent_node(joints[0]), J(0).rest, 0.04f, true, -1);
        base = b.node_of_control(base_c);
        b.fk(base);
        const int tip_c = control("Tip", "ik", ControlShape::Box, base, J(n() - 1).rest, 0.035f, true, base_c);
        tip = b.node_of_control(tip_c);
        b.fk(tip);
        const int anchor = b.add_node(mch(part + "MidAnchor"), base, Layer::Mch,
                                      tentacle_anchor(J(0).rest, J(n() - 1).rest, kTangent, sign));
        const int ints[3] = {base, tip, anchor};
        const float floats[2] = {kTangent, sign};
        b.add_custom_step(tentacle_anchor_step, StepReport::Constraint, ints, floats);
        const int mid_c = control("Mid", "ik", ControlShape::Arrows, anchor, b.rig().nodes[size_t(anchor)].rest, 0.03f, false, base_c);
        mid = b.node_of_control(mid_c);
        b.rig().nodes[size_t(mid)].offset = glm::mat4(1.0f);  // exactly on its anchor: no offset at rest
        b.fk(mid);
        anchor_node = anchor;

        ControlSpec s;
        s.name = make_name(side, part + "Settings", NodeKind::Control);
        s.kind = "switch";
        s.shape = ControlShape::Gear;
        s.size = ctx.size(0.025f);
        s.rotate = false;
        s.pick_parent = base_c;
        const glm::vec3 out = glm::vec3(J(0).rest[1]) * (sign * 0.05f * ctx.height);
        settings = b.add_control(module, side, ctx.root_node, frame_at(J(0).rest, J(0).position() + out), s);
        ikfk = b.add_attribute(settings, "ikFk", AttributeUnit::Percent, 0, 100, 0);
        stretch = b.add_attribute(settings, "stretch", AttributeUnit::Toggle, 0, 1, 1);
        curl = b.add_attribute(settings, "curl", AttributeUnit::Degrees, -180, 180, 0);
        wave = b.add_attribute(settings, "wave", AttributeUnit::Degrees, -180, 180, 0);
        phase = b.add_attribute(settings, "phase", AttributeUnit::Degrees, -180, 180, 0);
    }
    int anchor_node = -1;

    // The curve nodes (MCH) written by the curve step, measured at rest; the IK nodes hang from
    // them at the joints' rest frames, so at rest the joints are the skeleton's exactly.
    std::vector<int> make_ik() {
        std::vector<glm::vec3> points;
        for (int i = 0; i < n(); ++i) points.push_back(J(i).position());
        const glm::mat4 b0 = J(0).rest, b1 = J(n() - 1).rest;
        const float handle = kTangent * glm::length(points.back() - points.front());
        const CubicBezier rest{points.front(), points.front() + sign * glm::normalize(glm::vec3(b0[0])) * handle,
                               points.back() - sign * glm::normalize(glm::vec3(b1[0])) * handle, points.back()};
        const float c0 = bezier_length(rest);
        // Rest arc lengths: each joint at the arc length of the joints' path to it, scaled onto
        // the curve (a straight chain lies on its straight curve exactly).
        std::vector<float> path(size_t(n()), 0.0f);
        for (int i = 1; i < n(); ++i) path[size_t(i)] = path[size_t(i - 1)] + glm::length(points[size_t(i)] - points[size_t(i - 1)]);
        std::vector<int> ints{base, tip, anchor_node, mid, stretch, n()};
        std::vector<float> floats{kTangent, sign, c0};
        for (int i = 0; i < n(); ++i) floats.push_back(i == n() - 1 ? c0 : path[size_t(i)] * c0 / path.back());
        // Rest segment lengths: the chords between those curve points.
        ArcLengthTable table;
        build_arc_length_table(rest, table);
        std::vector<glm::vec3> on_curve;
        for (int i = 0; i < n(); ++i) on_curve.push_back(bezier_point(rest, bezier_param_at_length(rest, table, floats[3 + size_t(i)])));
        on_curve.front() = rest.p0;
        on_curve.back() = rest.p3;
        for (int i = 0; i + 1 < n(); ++i) floats.push_back(glm::length(on_curve[size_t(i + 1)] - on_curve[size_t(i)]));
        std::vector<int> curve;
        for (int i = 0; i < n(); ++i) {
            curve.push_back(b.add_node(mch(name_part(J(i).name) + "Curve"), i == 0 ? base : curve.back(),
                                       Layer::Mch, J(i).rest));
            ints.push_back(curve.back());
        }
        b.add_custom_step(tentacle_curve_step, StepReport::Solver, ints, floats);

        Rig& rig = b.rig();
        RigState state;
        state.resize(rig);
        evaluate(rig, rest_pose(rig), state);
        for (int node : curve) {
            RigNode& nd = rig.nodes[size_t(node)];
            nd.rest = state.world[size_t(node)];
            nd.offset = glm::inverse(rig.nodes[size_t(nd.parent)].rest) * nd.rest;
        }
        std::vector<int> ik;
        for (int i = 0; i < n(); ++i) {
            ik.push_back(b.add_node(mch(name_part(J(i).name) + "Ik"), curve[size_t(i)], Layer::Mch,
                                    J(i).rest));
            b.fk(ik.back());
        }
        return ik;
    }

    // FK: a circle per bone, chained from the base control; the tip joint follows the last.
    std::vector<int> make_fk() {
        std::vector<int> fk;
        int parent = base, pick = b.rig().nodes[size_t(base)].control;
        for (int i = 0; i < n(); ++i) {
            int node;
            if (i < n() - 1) {
                ControlSpec s = fk_spec(make_name(side, name_part(J(i).name) + "Fk", NodeKind::Control), ctx.size(0.03f), pick);
                s.order = RotateOrder::ZXY;
                const int c = b.add_control(module, side, parent, J(i).rest, s);
                node = b.node_of_control(c);
                pick = c;
            } else {
                node = b.add_node(mch(name_part(J(i).name) + "Fk"), parent, Layer::Mch, J(i).rest);
            }
            b.fk(node);
            fk.push_back(node);
            parent = node;
        }
        return fk;
    }

    // The IK/FK blend, then the curl and wave overlay into the DEF joints.
    void make_deform(const std::vector<int>& ik, const std::vector<int>& fk) {
        std::vector<int> ints{curl, wave, phase, n()}, out;
        for (int i = 0; i < n(); ++i) {
            const int blend = b.add_node(mch(name_part(J(i).name) + "Blend"), -1, Layer::Mch, J(i).rest);
            b.add_step(BlendStep{ik[size_t(i)], fk[size_t(i)], blend, ikfk});
            ints.push_back(blend);
        }
        for (int i = 0; i < n(); ++i) {
            const int parent = i == 0 ? ctx.parent_node(joints[0]) : out.back();
            out.push_back(b.add_node(J(i).name, parent, Layer::Def, J(i).rest));
            ctx.joint_node[size_t(joints[size_t(i)])] = out.back();
            ints.push_back(out.back());
        }
        b.add_custom_step(tentacle_overlay_step, StepReport::Constraint, ints, {});
        const int gear = b.node_of_control(settings);
        b.add_step(FollowStep{gear, out[0], glm::inverse(J(0).rest) * b.rig().nodes[size_t(gear)].rest});
    }

    void build() {
        side = J(0).side;
        sign = side == Side::Right ? -1.0f : 1.0f;
        part = chain_part(J(0).name);
        b.begin_module(module, type, side);
        make_controls();
        const std::vector<int> ik = make_ik();
        const std::vector<int> fk = make_fk();
        make_deform(ik, fk);
    }
};

// A tentacle is one chain of at least three joints, each the parent of the next.
bool is_chain(const Skeleton& skel, const std::vector<int>& joints) {
    if (joints.size() < 3) return false;
    for (size_t i = 1; i < joints.size(); ++i)
        if (skel.joints[size_t(joints[i])].parent != joints[i - 1]) return false;
    return true;
}

void build_tentacle_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    TentacleBuild t{b, ctx, module, type, ctx.joints_of(module)};
    if (!is_chain(ctx.skeleton, t.joints)) return build_chain_module(b, ctx, module, type);
    t.build();
}

}  // namespace

void register_tentacle_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "tentacle";
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<BlendStep>() | step_bit<FollowStep>() | step_bit<CustomStep>();
    t.build = build_tentacle_module;
    registry.add(t);
}

}  // namespace rs
