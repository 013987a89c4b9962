// The base limb that the arm, leg, frontLeg and hindLeg modules share (Rigify's limbs/limb_rigs):
// girdle, FK chain with an orient switch, two-bone IK with pole, stretch and lock, the IK/FK
// blend into the DEF joints, the reverse foot when the chain has a ball, and IK/FK matching
// roles. A module differs only by its options and traits.
#pragma once
#include "core/rig/module_registry.h"

#include <glm/glm.hpp>
#include <string>

namespace rs {

struct LimbOptions {
    bool leg = false;            // IK by default, a knee lock, the FK orient space "hips" (else "chest")
    bool hock = false;           // a hock pivot above the paw keeps a three-segment leg's hock angle
    bool forearm_twist = false;  // two twist joints share the wrist's twist along the lower bone
};

// Builds the limb; a module whose joints are not a limb (fewer than three below the girdle)
// becomes an FK chain.
void build_limb(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type,
                const LimbOptions& options);

// What every limb is: limb-like, with IK, the base limb's step kinds; and its pole side and
// hinge.
ModuleTraits limb_traits(const glm::vec3& pole_direction, int hinge_index);

}  // namespace rs
