// Neck and head (paper 8, Algorithm 2): the neck is a spline IK from the neck base to the head,
// the head is FK.
//   - C_neck_ctrl at the neck base (kind "fk"): its space is the chest, or the body when its
//     "followChest" toggle is off (steps 9-10: the neck-chest constraint switched on or off);
//     rotating it bends the base of the neck and carries the head. Its "twist" (degrees)
//     turns the neck about its length, spread along the neck by arc length, all of it at the
//     head (step 6); "stretch" (toggle, on) lets the neck extend and compress with its curve.
//   - C_head_ctrl (kind "head"): parented to the neck control (step 8), translating (forward,
//     back, side to side: requirements 2-3) and rotating; the curve's end. Its "headSpace"
//     (choice) picks where its orientation comes from: "chest" (the neck control, which
//     follows the chest), "body", or "world" (the placement control, so the head keeps its
//     orientation while the body and the chest turn: requirement 5). Its position always
//     follows the neck control.
//   - C_jaw_ctrl (FK, kind "fk") under the head; the head end and the jaw end are tips.
// The spline mechanism is add_spline_ik (modules/spline, shared with the spine): curve nodes with the joints
// hanging from them at their rest offsets, so the rest pose is the skeleton's exactly.
#include "core/rig/modules/neck/neck_module.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/modules/chain/chain_module.h"
#include "core/rig/modules/spline/spline_chain.h"
#include "core/rig/rig_builder.h"

#include <algorithm>

namespace rs {

namespace {

struct NeckBuild {
    RigBuilder& b;
    ModuleContext& ctx;
    const std::string& module;
    const std::string& type;
    std::vector<int> chain;  // neck base .. head
    int neck = -1, head = -1;  // controls
    int twist = -1, follow = -1, stretch = -1, space = -1;  // attributes

    const Skeleton& skel() const { return ctx.skeleton; }
    const Joint& J(int j) const { return ctx.skeleton.joints[j]; }

    // The controls of the spine, for pick-walking up from the neck.
    int chest_control() const {
        const Rig& rig = b.rig();
        for (size_t c = 0; c < rig.controls.size(); ++c)
            if (rig.controls[c].kind == "chest") return int(c);
        return ctx.body_node >= 0 ? rig.nodes[ctx.body_node].control : -1;
    }

    // A space step for `node`: each target's offset makes every choice give the node's rest.
    SpaceStep space_step(int node, std::array<int, 3> targets, int count, int attribute, bool orient_only) const {
        SpaceStep st{node, targets, {}, count, attribute, false, orient_only};
        for (int k = 0; k < count; ++k)
            st.offsets[k] = glm::inverse(b.rig().nodes[targets[k]].rest) * b.rig().nodes[node].rest;
        return st;
    }

    void make_neck_control() {
        const int base = chain.front();
        const int chest = ctx.parent_node(base);  // the chest joint's node (or what carries it)
        const int body = ctx.body_node >= 0 ? ctx.body_node : chest;
        ControlSpec s = fk_spec(make_name(Side::Center, "neck", NodeKind::Control), ctx.size(0.07f), chest_control());
        s.order = RotateOrder::ZYX;  // turning (X, up the neck) applied last, nodding (Z) first: tilt in the middle
        neck = b.add_control(module, Side::Center, chest, J(base).rest, s);
        twist = b.add_attribute(neck, "twist", AttributeUnit::Degrees, -180, 180, 0);
        // followChest: 1 (on) the neck base rides the chest, 0 (off) the body.
        follow = b.add_attribute(neck, "followChest", AttributeUnit::Toggle, 0, 1, 1);
        stretch = b.add_attribute(neck, "stretch", AttributeUnit::Toggle, 0, 1, 1);
        b.add_step(space_step(b.node_of_control(neck), {body, chest, -1}, 2, follow, false));
    }

    void make_head_control() {
        const int h = chain.back();
        ControlSpec s;
        s.name = make_name(Side::Center, name_part(J(h).name), NodeKind::Control);
        s.kind = "head";
        s.shape = ControlShape::Circle;
        s.size = ctx.size(0.09f);
        s.translate = true;
        s.order = RotateOrder::ZYX;  // X runs up through the head: turning last, nodding first
        s.pick_parent = neck;
        const int neck_node = b.node_of_control(neck);
        head = b.add_control(module, Side::Center, neck_node, J(h).rest, s);
        space = b.add_attribute(head, "headSpace", AttributeUnit::Choice, 0, 2, 0, {"chest", "body", "world"});
        const int body = ctx.body_node >= 0 ? ctx.body_node : neck_node;
        const int world = ctx.root_node >= 0 ? ctx.root_node : body;
        // Orientation only: the head stays on the neck whatever its orientation follows.
        b.add_step(space_step(b.node_of_control(head), {neck_node, body, world}, 3, space, true));
    }

    void make_neck() {
        const std::vector<int> curve =
            add_spline_ik(b, ctx, "C_neck", chain, b.node_of_control(neck), b.node_of_control(head), stretch, twist);
        for (size_t i = 0; i < chain.size(); ++i) add_deform_follow(b, ctx, chain[i], curve[i]);
    }

    // The rest of the module (the head end, the jaw and its end): FK below the head, tips plain.
    void make_extras() {
        std::vector<int> control_of(skel().joints.size(), -1);
        control_of[chain.back()] = head;
        for (int j : ctx.joints_of(module)) {
            if (std::find(chain.begin(), chain.end(), j) != chain.end()) continue;
            const Joint& joint = J(j);
            if (!joint.deform) {  // a tip: follows its parent
                const int node = b.add_node(joint.name, ctx.parent_node(j), Layer::Def, joint.rest);
                b.fk(node);
                ctx.joint_node[j] = node;
                continue;
            }
            const int pick = joint.parent >= 0 ? control_of[joint.parent] : -1;
            ControlSpec s = fk_spec(with_kind(joint.name, NodeKind::Control), ctx.size(0.04f), pick);
            s.order = RotateOrder::ZXY;  // the jaw opens about Z (first), side to side about Y (last)
            const int c = b.add_control(module, joint.side, ctx.parent_node(j), joint.rest, s);
            b.fk(b.node_of_control(c));
            control_of[j] = c;
            add_deform_follow(b, ctx, j, b.node_of_control(c));
        }
    }

    void build() {
        b.begin_module(module, type, Side::Center);
        make_neck_control();
        make_head_control();
        make_neck();
        make_extras();
    }
};

// The neck chain: from the module's first joint up to the head (the joint named "head", or the
// first joint where the chain branches or ends), each joint the parent of the next.
std::vector<int> neck_chain(const ModuleContext& ctx, const std::vector<int>& joints) {
    const Skeleton& skel = ctx.skeleton;
    int head = -1;
    for (int j : joints)
        if (name_part(skel.joints[j].name) == "head") head = j;
    std::vector<int> chain;
    if (head >= 0) {
        for (int j = head; j >= 0; j = skel.joints[j].parent) {
            chain.push_back(j);
            if (j == joints.front()) break;
        }
        std::reverse(chain.begin(), chain.end());
        if (chain.front() != joints.front()) chain.clear();
    } else {
        chain.push_back(joints.front());
        for (;;) {
            std::vector<int> kids;
            for (int j : joints)
                if (skel.joints[j].parent == chain.back()) kids.push_back(j);
            if (kids.size() != 1 || !skel.joints[kids[0]].deform) break;
            chain.push_back(kids[0]);
        }
    }
    return chain;
}

void build_neck_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    const std::vector<int> joints = ctx.joints_of(module);
    if (joints.empty()) return;
    NeckBuild neck{b, ctx, module, type, neck_chain(ctx, joints)};
    if (neck.chain.size() < 2 || neck.chain.size() > 16) return build_chain_module(b, ctx, module, type);
    neck.build();
}

}  // namespace

void register_neck_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "neck";
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<FollowStep>() | step_bit<SpaceStep>() | step_bit<SplineIkStep>();
    t.build = build_neck_module;
    registry.add(t);
}

}  // namespace rs
