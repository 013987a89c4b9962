// The tentacle's per-frame steps (CustomStep functions over flat parameters; no allocation, no
// names). The parameter layouts are written by tentacle_module.cpp.
//
// The curve: a cubic Bezier from the base control (p0) to the tip control (p3), its handles
// along the controls' chain axes (X, times `sign`: right-side frames are behaviour-mirrored)
// at `tangent` times the chord, then both inner handles moved by 4/3 of the mid control's
// offset from its anchor, which moves the curve's midpoint B(1/2) = (p0 + 3 p1 + 3 p2 + p3) / 8
// by exactly that offset: the curve passes through the mid control.
#pragma once
#include "core/rig/rig.h"

namespace rs {

// ints: base, tip, anchor (nodes); floats: tangent, sign.
// world[anchor] = the un-shifted curve's midpoint, turned halfway from the base to the tip
// (slerp): the mid control rides it, so it stays on the curve as the ends move.
void tentacle_anchor_step(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& state);

// ints: base, tip, anchor, mid (nodes), stretch (attribute), n, then n curve nodes;
// floats: tangent, sign, C0 (rest curve length), then n rest arc lengths a_i (a_0 = 0,
// a_{n-1} = C0), then n - 1 rest segment lengths L_i (chords between consecutive joints).
// Stretch on: joint i sits at arc length a_i * C / C0, so the last one is on the tip control.
// Stretch off: the joints walk the curve with their rest segment lengths (each the first point
// of the curve at distance L_i from the previous joint), straight on along the end tangent
// past its end: every segment keeps its length exactly. Frames: X along the segment (times
// sign), Z turned from the base's to the tip's by the rest arc length; the last joint takes
// the tip control's rotation.
void tentacle_curve_step(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& state);

// ints: curl, wave, phase (attributes), n, then n input nodes (the IK/FK blend), then n output
// nodes (DEF). Joint k of the chain's n - 1 bones turns about its Z by curl / (n - 1) and about
// its Y by b_k - b_{k-1}, where bone k points b_k = wave * cos(360 (k + 1/2) / (n - 1) + phase)
// degrees off its blended direction (b_{-1} = 0): one period of a side-to-side wave that
// travels along the chain as the phase turns. Each output is its parent output times the
// input chain's local transform times that turn, so lengths are the input's; with curl and
// wave zero the outputs are the inputs exactly.
void tentacle_overlay_step(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& state);

// The anchor frame of tentacle_anchor_step for base and tip world frames (used at build time
// for its rest).
glm::mat4 tentacle_anchor(const glm::mat4& base, const glm::mat4& tip, float tangent, float sign);

}  // namespace rs
