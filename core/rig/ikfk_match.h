// Seamless IK/FK switching: before a limb changes mode, the controls of the mode it goes to
// are placed to reproduce the current pose, so the joints do not move.
#pragma once
#include "core/rig/rig.h"

namespace rs {

// Sets the limb's FK controls from its current joints, then switches it to FK (ikFk = 0).
void switch_to_fk(const Rig& rig, RigPose& pose, RigState& scratch, int module);

// Places the IK control (through the foot pivots), the pole, and the toe lift from the current
// joints, then switches the limb to IK (ikFk = 100).
void switch_to_ik(const Rig& rig, RigPose& pose, RigState& scratch, int module);

}  // namespace rs
