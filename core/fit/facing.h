// Which way a character faces, read from its shape, for files that do not say it (OBJ, PLY,
// STL) or say it wrongly (a file's axes name its coordinate system, not where the modeller
// turned the character). RigStudio's frame has the character facing +Z with its mirror plane
// across X; a character loaded facing +X or -Z gets the template across or backwards.
#pragma once
#include "core/mesh/mesh.h"

#include <string>

namespace rs {

// Mirror matches (mirror_plane.h) across Z that beat those across X by this much (shares of
// the vertices) turn the character a quarter: it stands sideways. The shared characters
// facing +Z match 0.95 to 1.0 across X and 0.06 to 0.73 across Z.
constexpr float kSidewaysMargin = 0.1f;
// The feet's cue (fraction of the height; see find_facing) that says front from back. Where the
// shared characters' feet have toes or paws it is 0.040 to 0.264; where they are plain columns
// (spot, Stegosaurus, platformer Character) at most 0.006 either way.
constexpr float kFeetCue = 0.02f;
// The ends' cue for a quadruped (fraction of the height): 0.39 and 0.51 on the two whose feet
// say nothing; on the seven whose feet decide, -0.01 to 0.76, and where it clears 0.1 (five of
// them) it agrees with the feet.
constexpr float kEndsCue = 0.1f;

struct Facing {
    int quarter_turns = 0;  // turns about +Y (each takes +X to -Z) that make it face +Z
    std::string why;        // the cues, in words (also when it is left as it is)
    float mirror_x = 0.0f;  // find_mirror_plane of the mesh once turned, found on the way
    // The cues as measured with the mesh put square, before any half turn (fractions of the
    // height, positive towards +Z); `quadruped` as find_body_parts read it.
    float feet = 0.0f, ends = 0.0f;
    bool quadruped = false;
};

// How far to turn `mesh` (in RigStudio's frame, +Y up) about up so that it faces +Z:
// - sideways: it is more nearly mirror-symmetric across Z than across X (by kSidewaysMargin;
//   each across the plane through the origin or the bounding box's centre, the better);
// - backwards: its feet reach further behind their ankles than in front (toes and paws point
//   forward), or, when the feet say nothing, a quadruped's rear end rises higher than its front
//   end (a head is carried higher than a tail). With no cue it is left facing as it came.
Facing find_facing(const Mesh& mesh);

// Turns the mesh's positions and normals by quarter turns about +Y.
void turn_about_up(Mesh& mesh, int quarter_turns);

// Quarter turns as 0..3 (-1 is 3, 5 is 1).
inline int quarters_0_to_3(int quarter_turns) { return (quarter_turns % 4 + 4) % 4; }

}  // namespace rs
