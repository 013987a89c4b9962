#include "core/rig/build_rig.h"

#include "core/base/names.h"
#include "core/rig/rig_builder.h"

#include <algorithm>
#include <chrono>

namespace rs {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Modules (name, type) in the order their first joint appears: parents' modules build first.
std::vector<std::pair<std::string, std::string>> module_order(const Skeleton& skel) {
    std::vector<std::pair<std::string, std::string>> order;
    for (const Joint& j : skel.joints)
        if (std::none_of(order.begin(), order.end(), [&](const auto& m) { return m.first == j.module; }))
            order.emplace_back(j.module, j.type);
    return order;
}

float character_height(const Skeleton& skel) {
    float lo = 1e30f, hi = -1e30f;
    for (const Joint& j : skel.joints) {
        lo = std::min(lo, j.position().y);
        hi = std::max(hi, j.position().y);
    }
    return std::max(hi - lo, 1e-3f);
}

// A removed module: its joints are plain DEF nodes under their parents, frozen at rest.
void build_passive(RigBuilder& b, ModuleContext& ctx, const std::string& module) {
    for (int j : ctx.joints_of(module)) {
        const int node = b.add_node(ctx.skeleton.joints[j].name, ctx.parent_node(j), Layer::Def, ctx.skeleton.joints[j].rest);
        b.fk(node);
        ctx.joint_node[j] = node;
    }
}

// The control that animates a node: its own, or for a joint's DEF node the control named
// after the joint (C_chest_jnt -> C_chest_ctrl), which moves it through a mechanism.
int animating_control(const Rig& rig, int node) {
    if (rig.nodes[node].control >= 0) return rig.nodes[node].control;
    if (rig.nodes[node].layer != Layer::Def) return -1;
    return rig.find_control(with_kind(rig.nodes[node].name, NodeKind::Control));
}

// Pick-walk (Up) goes to the control the modules named; any control left without one walks
// to the nearest control above it in the node hierarchy (a clavicle to the chest, an ear to
// the head), so every control but the root has a parent to walk to.
void complete_pick_parents(Rig& rig) {
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        RigControl& ctrl = rig.controls[c];
        if (ctrl.pick_parent >= 0) continue;
        for (int n = rig.nodes[ctrl.node].parent; n >= 0; n = rig.nodes[n].parent) {
            const int above = animating_control(rig, n);
            if (above >= 0 && above != int(c)) {
                ctrl.pick_parent = above;
                break;
            }
        }
    }
}

}  // namespace

std::vector<int> ModuleContext::joints_of(const std::string& module) const {
    std::vector<int> out;
    for (size_t i = 0; i < skeleton.joints.size(); ++i)
        if (skeleton.joints[i].module == module) out.push_back(int(i));
    return out;
}

int ModuleContext::add_joint(const Joint& joint) {
    skeleton.joints.push_back(joint);
    joint_node.push_back(-1);
    return int(skeleton.joints.size()) - 1;
}

int ModuleContext::parent_node(int joint) const {
    const int p = skeleton.joints[joint].parent;
    return p >= 0 && joint_node[p] >= 0 ? joint_node[p] : root_node;
}

ControlSpec fk_spec(const std::string& name, float size, int pick_parent) {
    ControlSpec s;
    s.name = name;
    s.kind = "fk";
    s.shape = ControlShape::Circle;
    s.size = size;
    s.pick_parent = pick_parent;
    return s;
}

int add_deform_follow(RigBuilder& b, ModuleContext& ctx, int joint, int source) {
    const Joint& j = ctx.skeleton.joints[joint];
    const int node = b.add_node(j.name, ctx.parent_node(joint), Layer::Def, j.rest);
    b.add_step(FollowStep{node, source, glm::inverse(b.rig().nodes[source].rest) * j.rest});
    ctx.joint_node[joint] = node;
    return node;
}

BuildResult build_rig(const WidgetSet& widgets, const WidgetSet* defaults, const BuildOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    BuildResult result;
    Rig& rig = result.rig;
    rig.skeleton = build_skeleton(widgets, defaults);
    result.notes = rig.skeleton.notes;
    result.timings.skeleton_ms = ms_since(t0);

    const auto t1 = std::chrono::steady_clock::now();
    rig.height = character_height(rig.skeleton);
    std::vector<int> joint_node(rig.skeleton.joints.size(), -1);
    ModuleContext ctx{rig.skeleton, joint_node};
    ctx.height = rig.height;
    RigBuilder builder(rig);
    for (const auto& [module, type_name] : module_order(rig.skeleton)) {
        const ModuleType& type = find_module_type(type_name);
        // The root module carries the placement space everything hangs from: it stays.
        if (options.removed_modules.count(module) && type.traits.removable) {
            build_passive(builder, ctx, module);
            result.notes.push_back("module " + module + " removed: its joints stay at rest under their parents");
            continue;
        }
        const size_t modules_before = rig.modules.size(), first_step = rig.steps.size();
        type.build(builder, ctx, module, type_name);
        if (rig.modules.size() > modules_before) {
            rig.modules.back().first_step = int(first_step);
            rig.modules.back().step_count = int(rig.steps.size() - first_step);
        }
    }
    rig.deform_nodes = joint_node;
    complete_pick_parents(rig);
    result.timings.modules_ms = ms_since(t1);
    result.timings.total_ms = ms_since(t0);
    return result;
}

}  // namespace rs
