// Following a thin limb on the mirror plane (a tail) from its free end to the body, whichever
// way it runs: straight back, hanging down, or curled up over the rump. At each step the plane
// that cuts it most narrowly is taken, a front-to-back (Z) section one step forward or a
// horizontal one one step up or down: the plane most nearly across the limb there.
#pragma once
#include "core/fit/mesh_slicer.h"

#include <vector>

namespace rs {

struct ThinLimb {
    std::vector<glm::vec3> line;  // section centres from the free end to the last one before the body
    bool joined = false;          // it ended by meeting the body (a section suddenly much wider)
};

// From `start` (a point of the limb, e.g. the mesh's rearmost): the limb is followed towards the
// body and, when `start` is not its end (a hanging tail's rearmost point is halfway down it),
// the other way to its free end too. `step` between sections, `link` as MeshSlicer::slice;
// a section wider across the mirror plane (in X) than `grow_limit` times the median so far is
// the body.
ThinLimb follow_thin_limb(const MeshSlicer& slicer, const glm::vec3& start, float step, float link, float grow_limit, int max_steps);

}  // namespace rs
