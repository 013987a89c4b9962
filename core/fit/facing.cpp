#include "core/fit/facing.h"

#include "core/fit/body_parts.h"
#include "core/fit/mesh_slicer.h"
#include "core/geom/mirror_plane.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {

namespace {

// A quarter turn about +Y: +X goes to -Z, +Z to +X.
glm::vec3 quarter(const glm::vec3& p) { return {p.z, p.y, -p.x}; }

// How mirror-symmetric the mesh is across X (quick_mirror_plane: a character standing square
// matches either plane far better across X than across Z).
float symmetry_across_x(const Mesh& mesh) { return quick_mirror_plane(mesh).match; }

// The feet's cue: for each leg found standing on the ground, how much further its sole (the
// section at kFootSliceFraction) reaches in front of the leg's centre at 8% of the height than
// behind it, over the height; the mean over the legs. 0 when no legs are found.
float feet_cue(const BodyParts& parts) {
    float sum = 0.0f;
    int legs = 0;
    for (const auto* side : {&parts.left_legs, &parts.right_legs})
        for (const LimbTrack& track : *side) {
            if (track.samples.empty()) continue;
            const SliceCluster& sole = track.samples.front().piece;
            const float ankle = track_centre(track, parts.ground + 0.08f * parts.height).z;
            sum += ((sole.hi.z - ankle) - (ankle - sole.lo.z)) / parts.height;
            ++legs;
        }
    return legs ? sum / float(legs) : 0.0f;
}

// The ends' cue: the highest point of the front fifth of the length less that of the back
// fifth, over the height.
float ends_cue(const Mesh& mesh, const Bounds& b) {
    const float fifth = 0.2f * b.size().z;
    float front = b.min.y, back = b.min.y;
    for (const glm::vec3& p : mesh.positions) {
        if (p.z > b.max.z - fifth) front = std::max(front, p.y);
        if (p.z < b.min.z + fifth) back = std::max(back, p.y);
    }
    return (front - back) / std::max(b.size().y, 1e-12f);
}

std::string format(const char* pattern, double a, double b = 0.0) {
    char text[200];
    std::snprintf(text, sizeof text, pattern, a, b);
    return text;
}

}  // namespace

void turn_about_up(Mesh& mesh, int quarter_turns) {
    for (int k = 0; k < quarters_0_to_3(quarter_turns); ++k) {
        for (glm::vec3& p : mesh.positions) p = quarter(p);
        for (glm::vec3& n : mesh.normals) n = quarter(n);
    }
}

Facing find_facing(const Mesh& mesh) {
    Facing facing;
    if (mesh.positions.size() < 8) return facing;
    Mesh work = mesh;
    const float across_x = symmetry_across_x(work);
    turn_about_up(work, 1);
    const float across_z = symmetry_across_x(work);
    const bool sideways = across_z > across_x + kSidewaysMargin;
    if (!sideways) turn_about_up(work, -1);
    facing.quarter_turns = sideways ? 1 : 0;
    facing.why = sideways ? format("it stands sideways (mirror-symmetric across Z: %.2f of the vertices; across X: %.2f)", across_z, across_x)
                          : "";
    facing.mirror_x = find_mirror_plane(work);
    shift_x(work, -facing.mirror_x);
    const MeshSlicer slicer(work);
    const BodyParts parts = find_body_parts(slicer);
    const float feet = feet_cue(parts), ends = ends_cue(work, compute_bounds(work));
    facing.feet = feet, facing.ends = ends, facing.quadruped = parts.kind == "quadruped";
    std::string cue;
    int sign = 0;
    if (std::fabs(feet) >= kFeetCue) {
        sign = feet > 0.0f ? 1 : -1;
        cue = format(sign > 0 ? "its feet reach %.3f of the height further in front of their ankles than behind"
                              : "its feet reach %.3f of the height further behind their ankles than in front",
                     std::fabs(feet));
    } else if (parts.kind == "quadruped" && std::fabs(ends) >= kEndsCue) {
        sign = ends > 0.0f ? 1 : -1;
        cue = format(sign > 0 ? "its front end rises %.2f of the height above its rear end" : "its rear end rises %.2f of the height above its front end",
                     std::fabs(ends));
    } else {
        cue = "nothing in its shape tells its front from its back: left as it came";
    }
    if (sign < 0) facing.quarter_turns += 2, facing.mirror_x = -facing.mirror_x;  // a half turn takes x to -x
    facing.why += (facing.why.empty() ? "" : "; ") + cue;
    return facing;
}

}  // namespace rs
