// Fitting the quadruped template to a four-legged body.
#pragma once
#include "core/fit/body_parts.h"
#include "core/fit/fit_tools.h"

namespace rs {

// Each leg along its column (heights by the template's proportions of the spine height at that
// leg), paws and pivots from the foot's section, the spine through the middle of the body's
// front-to-back sections from the hind legs to the front legs, the neck and head along the
// sections followed back from the nose, the tail from the rearmost point.
void fit_quadruped(FitTarget& t, const MeshSlicer& slicer, const BodyParts& parts);

// The chest sits over the front legs' tops (the tuned constants are in fit_params.h).
constexpr float kChestInset = 0.0f;

}  // namespace rs
