// Where a character's mirror plane is across X. RigStudio's frame puts it at x = 0 (the fit, the
// left/right mirroring of widgets and poses and the symmetric weights all assume it), but a
// character modelled or exported away from the origin has it elsewhere: fitted as it is, the
// template lands off the body (spot moved 0.2 to its left: the root 34% of the diagonal off).
#pragma once
#include "core/mesh/mesh.h"

namespace rs {

// The share of the vertices (a sample of at most 4,000) whose mirror image across the plane
// x = c has a vertex within 1% of the bounding box's diagonal: 1 for a mirror-symmetric mesh
// about that plane.
float mirror_match(const Mesh& mesh, float c);

// The better of the planes x = 0 and the bounding box's centre (x = 0 on a tie), with its
// mirror_match: enough for a character standing square, and a fraction of
// find_mirror_plane's cost (no vote; one point grid for both planes).
struct MirrorGuess {
    float x = 0.0f, match = 0.0f;
};
MirrorGuess quick_mirror_plane(const Mesh& mesh);

// The plane x = c the mesh is most nearly mirror-symmetric about (mirror_match), among x = 0,
// the bounding box's centre and the plane that most pairs of vertices level in Y and Z lie
// either side of (a vote: true mirror pairs all agree). x = 0 is kept unless another matches
// more than twice as many vertices: a centred character holding a prop in one hand keeps its
// plane, and one standing off centre with the prop is found by its body, not its box.
float find_mirror_plane(const Mesh& mesh);

// Moves every vertex by dx along X.
void shift_x(Mesh& mesh, float dx);

}  // namespace rs
