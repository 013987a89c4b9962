// How far a character is turned about up off the axes. RigStudio's frame wants its mirror
// plane across X (the facing turns it by quarters when it is across Z), but a character
// modelled or exported turned by some angle, 10 or 30 degrees, has its plane across neither.
// The 16 shared characters turned 11.5 degrees were fitted so: eight of the nine quadrupeds got
// the biped template, the T-rex the quadruped one, George other parts, and the other six's
// widgets landed 6 to 38% of the diagonal off.
#pragma once
#include "core/mesh/mesh.h"

namespace rs {

// Mirror matches (mirror_match's measure: the share of sampled vertices whose image has a
// vertex within 1% of the diagonal) turned off the axes that beat the best square one by this
// much turn the character: it was modelled turned. Square, the 16 shared characters (each
// facing the four ways) gain nothing by any turn (the scan's best is square); turned by 2 to
// 44 degrees, at least 0.039 (test_mirror_yaw.cpp measures both). A turn of 1 degree falls
// between the scan's directions and is left as it is.
constexpr float kYawMargin = 0.03f;

struct MirrorYaw {
    float degrees = 0.0f;        // turn about up (yaw_about_up) that squares it, in (-45, 45]
    float match = 0.0f;          // the best mirror match found turned (by `degrees` when turned)
    float square_match = 0.0f;   // the best with no turn, across X or across Z
};

// The turn that puts the mirror plane across X or Z, 0 when the mesh is square already (or
// no turn beats square by kYawMargin). A coarse scan of the plane's direction every 2 degrees
// (its offset through the origin, the vertices' centroid or the middle of their span), then
// pairs: a vertex and its mirror image's nearest vertex lie on a line along the plane's
// normal, so their differences, summed, give the normal more exactly.
MirrorYaw find_mirror_yaw(const Mesh& mesh);

// A point (or direction) turned about +Y by `degrees`, counter-clockwise seen from above, as
// turn_about_up's quarters: +X towards -Z.
glm::vec3 yawed(const glm::vec3& p, float degrees);

// Turns the mesh's positions and normals by yawed. 0 leaves it exactly as it is.
void yaw_about_up(Mesh& mesh, float degrees);

}  // namespace rs
