// Which axis is up, read from the shape, for files that do not say it (OBJ, PLY, OFF, STL):
// RigStudio reads them +Y up, but Blender, 3D printing and scanning write +Z up, and such a
// character, read +Y up, lies face down with its head at +Z and gets the template across it.
#pragma once
#include "core/mesh/axes.h"
#include "core/mesh/mesh.h"

#include <string>

namespace rs {

// Read +Z up (front -Y, as Blender has it), the legs must reach this many times as high as
// read +Y up (leg_reach). On the 16 shared characters standing, facing each of the four ways,
// reading them +Z up gives at most 1.04 times (Quaternius George, whose legs are short: 0.18
// either way); laid down facing each way, standing them up gives 3.27 times or more, except
// George face down (1.02 and 0.96) and the Stegosaurus laid with its front at +Y (1.84: read +Y
// up it stands on its tail). A margin under 1.84 would stand that one up too, but it would be
// chosen on that one case and lie nearer George standing; a character read rightly must not be
// laid down, so 2 is kept.
constexpr float kUprightMargin = 2.0f;

// How high the legs found standing on the ground (find_body_parts) reach before they join the
// body, on average, over the mesh's largest extent: a standing character's legs are a third to
// a half of its height; lying, what touches the ground is a shoulder, a knee or nothing. The
// mesh is put square first (turned by its mirror yaw, core/geom/mirror_yaw.h, then facing ±Z
// or ±X, whichever mirrors better across X), so that a character standing sideways or turned
// off the axes has its left and right feet either side of x = 0.
float leg_reach(const Mesh& mesh);

struct Upright {
    bool z_up = false;  // the file is +Z up: read it with z_up_axes()
    std::string why;    // the cue in words, when z_up
    float yaw = 0.0f;   // the mirror yaw (find_mirror_yaw) of the mesh read so, found on the way
};

// Whether a mesh read +Y up (Axes{}) stands better read +Z up (by kUprightMargin).
Upright find_upright(const Mesh& mesh);

// The axes that read a +Z-up file upright: front -Y, up +Z (Blender's convention; a character
// facing +Y instead is then turned about up by the facing, core/fit/facing.h).
inline Axes z_up_axes() { return Axes{"-Y", "+Z"}; }

// Rotates the mesh's positions and normals from the file's frame read +Y up to z_up_axes().
void stand_up(Mesh& mesh);

}  // namespace rs
