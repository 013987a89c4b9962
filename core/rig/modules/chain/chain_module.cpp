// Any chain without a dedicated module (ears, a jaw, an added part): one FK control per joint,
// chained like the joints; tips (joints with no bone below) get no control.
#include "core/rig/modules/chain/chain_module.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/rig_builder.h"

namespace rs {

void build_chain_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    const std::vector<int> joints = ctx.joints_of(module);
    if (joints.empty()) return;
    b.begin_module(module, type, ctx.skeleton.joints[joints[0]].side);
    std::vector<int> control_of(ctx.skeleton.joints.size(), -1);
    for (int j : joints) {
        const Joint& joint = ctx.skeleton.joints[j];
        const int p = joint.parent;
        const bool chained = p >= 0 && control_of[p] >= 0;
        if (!joint.deform) {  // a tip: follows its parent, nothing to animate
            const int node = b.add_node(joint.name, ctx.parent_node(j), Layer::Def, joint.rest);
            b.fk(node);
            ctx.joint_node[j] = node;
            continue;
        }
        const int parent_node = chained ? b.node_of_control(control_of[p]) : ctx.parent_node(j);
        const std::string name = with_kind(joint.name, NodeKind::Control);
        const int c = b.add_control(module, joint.side, parent_node, joint.rest,
                                    fk_spec(name, ctx.size(0.04f), chained ? control_of[p] : -1));
        b.fk(b.node_of_control(c));
        control_of[j] = c;
        add_deform_follow(b, ctx, j, b.node_of_control(c));
    }
}

void register_chain_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "chain";
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<FollowStep>();
    t.build = build_chain_module;
    registry.add(t);
}

}  // namespace rs
