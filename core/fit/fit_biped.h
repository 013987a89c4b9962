// Fitting the biped template to a standing two-legged body (T- or A-pose arms).
#pragma once
#include "core/fit/body_parts.h"
#include "core/fit/fit_tools.h"

namespace rs {

// Legs along their column centres, the pelvis above the crotch, the spine through the torso's
// middle, the arms along their sections from the hand tip to the armpit (or, for arms that
// hang, from the hand's end up to the torso; the hand carried onto the arm, then its fingers
// fitted by fit_hand.h), the neck at the narrowest section above the shoulders, the head
// above it and the ear chains (if the set has them) along the appendages rising from the skull.
// A torso carried horizontally (a T-rex) takes its spine, neck and head from horizontal_torso.h
// instead. Parts not found keep the template placement, with a note. `parts.kind` must be "biped".
void fit_biped(FitTarget& t, const MeshSlicer& slicer, const BodyParts& parts);

// Constants (the tuned ones are in FitParams, fit_params.h).
constexpr float kArmStepFraction = 0.01f;  // of the height, between arm sections
constexpr float kArmTallestSection = 0.2f; // of the height: a taller section across the arm is the torso
// An ear chain's first joint: this fraction of the way from the head joint to the ear's base.
// Not tuned (one of the 14 characters has ears): halfway, inside the skull under the ear.
constexpr float kEarRootFraction = 0.5f;

}  // namespace rs
