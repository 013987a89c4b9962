// Arms that hang rather than reach out: a T-rex's small arms, a character's arms held along
// its body. Found in horizontal sections: the lowest piece on one side above the feet that is
// not a leg is the hand's end; followed up until it joins the torso.
#pragma once
#include "core/fit/body_parts.h"

#include <vector>

namespace rs {

// The arm's line from the shoulder (above the junction with the torso by the arm's thickness
// there, as a hanging arm meets the body below its joint) down to the hand's lowest point, for
// side `sign` (+1 left). Empty when no such limb is found below `crotch` plus the legs' length.
std::vector<glm::vec3> find_hanging_arm(const MeshSlicer& slicer, const BodyParts& parts, float crotch, float sign);

}  // namespace rs
