#include "core/fit/upright.h"

#include "core/fit/body_parts.h"
#include "core/fit/facing.h"
#include "core/fit/mesh_slicer.h"
#include "core/geom/mirror_plane.h"

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

// The mesh put square, its mirror plane at x = 0 (find_body_parts looks for left legs at +X and
// right legs at -X): as it is or turned a quarter about up, whichever mirrors better across X,
// moved onto that quick plane. A character standing sideways has its feet side by side along
// Z, where the plane x = 0 cuts through both (the facing turns it for good later, and finds its
// plane by the full vote, once it stands).
Mesh put_square(const Mesh& mesh) {
    Mesh turned = mesh;
    turn_about_up(turned, 1);
    const MirrorGuess as_is = quick_mirror_plane(mesh), quarter = quick_mirror_plane(turned);
    const bool turn = quarter.match > as_is.match;
    Mesh work = turn ? std::move(turned) : mesh;
    shift_x(work, -(turn ? quarter.x : as_is.x));
    return work;
}

}  // namespace

float leg_reach(const Mesh& mesh) {
    const Mesh work = put_square(mesh);
    const MeshSlicer slicer(work);
    const BodyParts parts = find_body_parts(slicer);
    float sum = 0.0f;
    int legs = 0;
    for (const auto* side : {&parts.left_legs, &parts.right_legs})
        for (const LimbTrack& track : *side) sum += track.end_value - parts.ground, ++legs;
    const glm::vec3 size = compute_bounds(work).size();
    const float largest = std::max({size.x, size.y, size.z, 1e-12f});
    return legs ? sum / float(legs) / largest : 0.0f;
}

void stand_up(Mesh& mesh) {
    const glm::mat3 r = axes_to_canonical(z_up_axes());
    for (glm::vec3& p : mesh.positions) p = r * p;
    for (glm::vec3& n : mesh.normals) n = r * n;
}

Upright find_upright(const Mesh& mesh) {
    Upright upright;
    if (mesh.positions.size() < 8) return upright;
    Mesh standing = mesh;
    stand_up(standing);
    const float as_read = leg_reach(mesh), z_up = leg_reach(standing);
    upright.z_up = z_up > kUprightMargin * as_read;
    if (upright.z_up) {
        char why[160];
        std::snprintf(why, sizeof why, "read +Z up its legs reach %.2f of its size, read +Y up %.2f", double(z_up), double(as_read));
        upright.why = why;
    }
    return upright;
}

}  // namespace rs
