// Evaluating a rig: the steps of the rig's program run in order over the preallocated state,
// as an ozz job does: no allocation, no look-up by name, the same pose giving the same bits.
#pragma once
#include "core/rig/rig.h"

namespace rs {

// Evaluates the pose into state.world (state must be resized for this rig). Deterministic.
void evaluate(const Rig& rig, const RigPose& pose, RigState& state);

}  // namespace rs
