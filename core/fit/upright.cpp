#include "core/fit/upright.h"

#include "core/fit/body_parts.h"
#include "core/fit/facing.h"
#include "core/fit/mesh_slicer.h"
#include "core/geom/mirror_plane.h"
#include "core/geom/mirror_yaw.h"

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

// The mesh put square, its mirror plane at x = 0 (find_body_parts looks for left legs at +X and
// right legs at -X): turned about up by its mirror yaw (a character modelled turned off the
// axes), then as it is or turned a quarter, whichever mirrors better across X, moved onto that
// quick plane. A character standing sideways has its feet side by side along Z, where the
// plane x = 0 cuts through both (the facing turns it for good later, and finds its plane by the
// full vote, once it stands). `yaw`: the mirror yaw's turn.
Mesh put_square(const Mesh& mesh, float& yaw) {
    Mesh square = mesh;
    yaw = find_mirror_yaw(mesh).degrees;
    yaw_about_up(square, yaw);
    Mesh turned = square;
    turn_about_up(turned, 1);
    const MirrorGuess as_is = quick_mirror_plane(square), quarter = quick_mirror_plane(turned);
    const bool turn = quarter.match > as_is.match;
    Mesh work = turn ? std::move(turned) : std::move(square);
    shift_x(work, -(turn ? quarter.x : as_is.x));
    return work;
}

// leg_reach, with the mirror yaw found on the way.
float leg_reach(const Mesh& mesh, float& yaw) {
    const Mesh work = put_square(mesh, yaw);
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

}  // namespace

float leg_reach(const Mesh& mesh) {
    float yaw = 0.0f;
    return leg_reach(mesh, yaw);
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
    float yaw_as_read = 0.0f, yaw_z_up = 0.0f;
    const float as_read = leg_reach(mesh, yaw_as_read), z_up = leg_reach(standing, yaw_z_up);
    upright.z_up = z_up > kUprightMargin * as_read;
    upright.yaw = upright.z_up ? yaw_z_up : yaw_as_read;
    if (upright.z_up) {
        char why[160];
        std::snprintf(why, sizeof why, "read +Z up its legs reach %.2f of its size, read +Y up %.2f", double(z_up), double(as_read));
        upright.why = why;
    }
    return upright;
}

}  // namespace rs
