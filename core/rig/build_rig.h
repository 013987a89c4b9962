// One click: (widgets, template, options) -> rig. A pure function: the same inputs build the
// same rig, bit for bit. Each body part is an independent module; a removed module's joints
// simply follow their parents, so the rest of the rig still evaluates, saves and exports.
// Each module's type (from its widgets) picks its build in the module registry.
#pragma once
#include "core/rig/module_registry.h"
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

// Control shape size and colour conventions shared by the modules.
ControlSpec fk_spec(const std::string& name, float size, int pick_parent);

// A DEF node for a skeleton joint that follows `source` (same rest frame assumed).
int add_deform_follow(RigBuilder& b, ModuleContext& ctx, int joint, int source);

}  // namespace rs
