// Long appendages rising from the skull (ears, horns, antennae): the mesh's top is not one
// piece across the mirror plane but one piece a side, each followed down through horizontal
// sections until it joins a piece across the mirror plane (the skull). The biped gets an ear
// chain per side along them, and the skull (where the head chain ends) stops below them.
#pragma once
#include "core/fit/track_limb.h"

namespace rs {

struct HeadAppendages {
    bool found = false;
    float base = 0.0f;      // the lowest plane where both are still separate: the skull's top
    LimbTrack left, right;  // from the top down; right as measured (not mirrored)
};

// Shorter than this fraction of the height, a pair of bumps on the top (hair tufts, small
// horns) gets no chain. Not tuned: the one character with long ears has them at 0.19.
constexpr float kAppendageMinFraction = 0.08f;

// `step` between sections and `link` as for the legs (body_parts.h).
HeadAppendages find_head_appendages(const MeshSlicer& slicer, float step, float link);

}  // namespace rs
