// The neck's line of a character whose head points forward (+z): a quadruped, or a biped whose
// body lies horizontal. The snout is the front-most vertex; the sections are followed back
// from it to the chest, and their centres (on the mirror plane) make the line.
#pragma once
#include "core/fit/body_parts.h"
#include "core/fit/track_limb.h"

#include <functional>
#include <vector>

namespace rs {

constexpr float kSnoutStepFraction = 0.01f;  // of the bounds' length, between neck and head sections

// From `chest` through the section centres to the snout (the front-most vertex above `min_y`),
// the sections tracked back to `chest_z`; `stop` (may be empty) ends the track as in
// track_limb. Empty when no vertex lies in front of chest_z.
std::vector<glm::vec3> snout_line(const MeshSlicer& slicer, const BodyParts& parts, const glm::vec3& chest, float chest_z, float min_y,
                                  const std::function<bool(const SliceCluster&)>& stop = {});

}  // namespace rs
