// Fitting a tail chain: followed from the rearmost point of the mesh, through the sections that
// cut it most narrowly (follow_thin_limb.h), until it joins the body; then the tail widgets
// placed along that line.
#pragma once
#include "core/fit/body_parts.h"
#include "core/fit/fit_tools.h"

namespace rs {

// `chain` starts at the widget the tail hangs from (the pelvis or hips) and ends at the tip.
// `base_z`: the rearmost point must lie behind it, and the tail is followed for at most twice as
// many steps as there are from there to base_z. Returns false (template kept, a note added)
// when no tail is found behind `base_z`.
bool fit_tail(FitTarget& t, const MeshSlicer& slicer, const BodyParts& parts, const std::vector<std::string>& chain,
              float base_z);

constexpr float kTailStepFraction = 0.01f;  // of the bounds' length, between tail sections

}  // namespace rs
