// The tail: an FK chain of circles (C_tail1_ctrl ..; the tip has none) from the pelvis, and two
// attributes on the first control that pose the whole tail through driven keys:
//   curl  (degrees, -180..180, 0 at rest)  every joint bends by curl / n about its Z, so the
//         tail's total bend is `curl`: positive curls it up (centre joints: Z to the left,
//         a positive Z rotation lifts a tail pointing back), negative tucks it down;
//   wave  (degrees, -180..180, 0 at rest)  a side-to-side S (about the joints' Y): the tail's
//         sideways offset follows one period of a sine along it, its bone k (of n) pointing
//         wave * cos(360 (k + 1/2) / n) degrees off its rest direction, so the tail sways out on
//         one side, crosses over, and its tip comes back in line with the base. Joint k bends
//         by the difference between its bone's angle and its parent bone's.
// Driven rotations sit on the FK controls' own nodes (after the channels, see DrivenStep), so
// the controls stay zero and the animator's rotations add on top.
#include "core/rig/modules/tail/tail_module.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/rig_builder.h"

#include <cmath>

namespace rs {

namespace {

constexpr float kPi = 3.14159265358979f;

struct TailBuild {
    RigBuilder& b;
    ModuleContext& ctx;
    const std::string& module;
    const std::string& type;
    std::vector<int> joints;
    int curl = -1, wave = -1;

    const Joint& J(int j) const { return ctx.skeleton.joints[j]; }

    void linear(int node, int attribute, int axis, float slope) {
        if (slope == 0.0f) return;
        const DrivenKey keys[2] = {{-180.0f, -180.0f * slope}, {180.0f, 180.0f * slope}};
        b.add_step(DrivenStep{node, attribute, axis, make_driven_curve(keys)});
    }

    // Pick-walking up from the tail's base reaches the hips (or the body).
    int base_pick() const {
        const Rig& rig = b.rig();
        for (size_t c = 0; c < rig.controls.size(); ++c)
            if (rig.controls[c].kind == "hips") return int(c);
        return ctx.body_node >= 0 ? rig.nodes[ctx.body_node].control : -1;
    }

    void build() {
        b.begin_module(module, type, J(joints[0]).side);
        int bones = 0;
        for (int j : joints) bones += J(j).deform ? 1 : 0;
        std::vector<int> control_of(ctx.skeleton.joints.size(), -1);
        int first = -1, index = 0;
        for (int j : joints) {
            const Joint& joint = J(j);
            if (!joint.deform) {  // the tip follows its parent
                const int node = b.add_node(joint.name, ctx.parent_node(j), Layer::Def, joint.rest);
                b.fk(node);
                ctx.joint_node[j] = node;
                continue;
            }
            const int p = joint.parent;
            const bool chained = p >= 0 && control_of[p] >= 0;
            ControlSpec s = fk_spec(with_kind(joint.name, NodeKind::Control), ctx.size(0.035f), chained ? control_of[p] : base_pick());
            s.order = RotateOrder::ZXY;  // side swing (Y) last, up-down (Z) first, twist (X) in the middle
            const int c = b.add_control(module, joint.side, chained ? b.node_of_control(control_of[p]) : ctx.parent_node(j),
                                        joint.rest, s);
            const int node = b.node_of_control(c);
            if (first < 0) {
                first = c;
                curl = b.add_attribute(c, "curl", AttributeUnit::Degrees, -180, 180, 0);
                wave = b.add_attribute(c, "wave", AttributeUnit::Degrees, -180, 180, 0);
            }
            // Y (wave) then Z (curl): the same order as the channels (ZXY applies Y last).
            const auto bone_angle = [&](int k) { return k < 0 ? 0.0f : std::cos(2.0f * kPi * (float(k) + 0.5f) / float(bones)); };
            linear(node, wave, 1, bone_angle(index) - bone_angle(index - 1));
            linear(node, curl, 2, 1.0f / float(bones));
            b.fk(node);
            control_of[j] = c;
            add_deform_follow(b, ctx, j, node);
            ++index;
        }
    }
};

void build_tail_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    TailBuild tail{b, ctx, module, type, ctx.joints_of(module)};
    if (tail.joints.empty()) return;
    tail.build();
}

}  // namespace

void register_tail_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "tail";
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<DrivenStep>() | step_bit<FollowStep>();
    t.build = build_tail_module;
    registry.add(t);
}

}  // namespace rs
