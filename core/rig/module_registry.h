// Rig module types. Each type lives in its own folder, core/rig/modules/NAME/, whose
// NAME_module.cpp registers the type's name, traits and build function here. CMake scans the
// folders and generates the list of registration functions (module_list.inc), which the
// registry calls once, explicitly (a static library would drop self-registering objects).
// The build, the skeleton, the guide checks and the picker read types from here, never from
// a list of type names; a type nobody registered builds as the FK chain ("chain").
#pragma once
#include "core/rig/rig.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace rs {

class RigBuilder;
struct ModuleContext;

// Adds the nodes, controls, attributes and steps of one module (`module` is its name, "L_arm";
// `type` its type, "arm").
using ModuleBuilder = void (*)(RigBuilder&, ModuleContext&, const std::string& module, const std::string& type);

// Where the picker draws a module's controls: in the body view, or in a hand's inset seen
// from above (side controls only).
enum class PickerPlacement { Body, HandInset };

struct ModuleTraits {
    // The chain bends in a plane (arms, legs, hands, fingers): joints get Y towards the fold,
    // away from the pole side, and Z as the bend plane's normal (see skeleton.h).
    bool limb_like = false;
    // The pole side used when a limb-like chain is too straight to tell (world, T-pose).
    glm::vec3 pole_direction{0, 0, 1};
    // The joint along the chain (from the module's first joint) where it hinges (elbow, knee),
    // for the guide checks; -1 for none.
    int hinge_index = -1;
    // Checked for straightness as a whole, first bone against last (fingers).
    bool curls_as_whole = false;
    // Builds an IK chain with IK/FK matching roles (RigModule::limb, RigModule::has_ik).
    bool has_ik = false;
    // Removing the module leaves its joints at rest; the root cannot go (everything hangs from it).
    bool removable = true;
    PickerPlacement picker = PickerPlacement::Body;
    // A rig with this module is drawn in the picker from its left side (a quadruped's hind leg).
    bool picker_side_view = false;
    // The step kinds (step_bit) its build emits; the registry tests hold the build to it.
    unsigned step_kinds = 0;
};

struct ModuleType {
    std::string name;  // "arm", "frontLeg": the folder's name and the templates' "type"
    ModuleTraits traits;
    ModuleBuilder build = nullptr;
};

class ModuleRegistry {
public:
    void add(const ModuleType& type);  // a later type of the same name replaces the earlier
    const ModuleType* find(const std::string& name) const;  // null when not registered
    const std::vector<ModuleType>& types() const { return types_; }

private:
    std::vector<ModuleType> types_;
};

// Every module type found in core/rig/modules/, registered on first use.
const ModuleRegistry& module_registry();
// The registered type, or the FK chain ("chain") for a type nobody registered.
const ModuleType& find_module_type(const std::string& name);

}  // namespace rs
