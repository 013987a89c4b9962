// One click: (widgets, template, options) -> rig. A pure function: the same inputs build the
// same rig, bit for bit. Each body part is an independent module; a removed module's joints
// simply follow their parents, so the rest of the rig still evaluates, saves and exports.
#pragma once
#include "core/rig/rig.h"
#include "core/rig/rig_builder.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace rs {

struct BuildOptions {
    std::set<std::string> removed_modules;  // e.g. {"L_arm"}
};

struct BuildTimings {
    double skeleton_ms = 0, modules_ms = 0, total_ms = 0;
};

struct BuildResult {
    Rig rig;
    std::vector<std::string> notes;  // fallbacks taken, in words
    BuildTimings timings;
};

// Throws BuildError for impossible input (zero-length bones). `defaults` is the template as
// placed on this character (nullable), used for bend directions of straight limbs.
BuildResult build_rig(const WidgetSet& widgets, const WidgetSet* defaults, const BuildOptions& options = {});

// What modules see while building: the skeleton, the node that carries each joint so far,
// and the shared spaces (world placement and body controls).
struct ModuleContext {
    Skeleton& skeleton;            // modules may add helper joints (twist joints)
    std::vector<int>& joint_node;  // skeleton joint -> DEF node, -1 until its module builds it
    int root_node = -1;            // placement control node (world space of the character)
    int body_node = -1;            // body (centre of gravity) control node
    int chest_node = -1;           // set by the spine module
    float height = 1.0f;

    std::vector<int> joints_of(const std::string& module) const;  // skeleton order
    int add_joint(const Joint& joint);  // appends a joint (parent already built); its index
    int parent_node(int joint) const;  // the node carrying the joint's parent, or root_node
    float size(float fraction) const { return fraction * height; }
};

// A module builder adds nodes, controls, attributes and steps for one module.
using ModuleBuilder = void (*)(RigBuilder&, ModuleContext&, const std::string& module);

// Control shape size and colour conventions shared by the modules.
ControlSpec fk_spec(const std::string& name, float size, int pick_parent);

// Module builders (core/rig/modules/*.cpp).
void build_root_module(RigBuilder&, ModuleContext&, const std::string& module);
void build_fk_chain_module(RigBuilder&, ModuleContext&, const std::string& module);
void build_limb_module(RigBuilder&, ModuleContext&, const std::string& module);
void build_spine_module(RigBuilder&, ModuleContext&, const std::string& module);
void build_neck_module(RigBuilder&, ModuleContext&, const std::string& module);
void build_hand_module(RigBuilder&, ModuleContext&, const std::string& module);
void build_tail_module(RigBuilder&, ModuleContext&, const std::string& module);

// The builder for a module type ("arm", "spine", ...); the FK chain for types without one.
ModuleBuilder module_builder(const std::string& type);

// A DEF node for a skeleton joint that follows `source` (same rest frame assumed).
int add_deform_follow(RigBuilder& b, ModuleContext& ctx, int joint, int source);

// The spline IK mechanism the spine and the neck share (core/rig/modules/spine_module.cpp):
// curve nodes for `chain` (skeleton joints, parent to child, 2..16) driven from the start to
// the end control node; returns each joint's curve node.
std::vector<int> add_spline_ik(RigBuilder& b, const ModuleContext& ctx, const std::string& prefix,
                               const std::vector<int>& chain, int start_control_node, int end_control_node,
                               int stretch, int twist);

}  // namespace rs
