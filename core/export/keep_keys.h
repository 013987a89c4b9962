// Keeping a clip's own keys in the export where the rig maps one control to one joint (issue
// #15: "baked at the clip's fps, or kept as the same keys where the rig's mapping is one to
// one"). Decided by probing, not by the rig's structure, so it holds for any module:
// - a joint qualifies when, of every control channel and every custom attribute moved one at a
//   time, only channels of one control change its local transform (an FK control driving it
//   directly; IK, splines, blends, spaces and driven attributes bring in other inputs), probed
//   at the clip's first frame and at a pose away from rest (where an IK chain leaves its FK one);
// - its translation is kept when the keys it depends on are all stepped (STEP), all linear
//   (LINEAR), or linear and smooth without steps (CUBICSPLINE, the Hermite tangents mapped
//   through the translation's affine dependence on the translate channels, per second);
// - its rotation is kept when the keys it depends on are all stepped (STEP), or only one rotate
//   channel varies and its keys are linear (LINEAR): a linear Euler blend of several axes is no
//   slerp, but a turn about one axis at a steady rate between fixed rotations is one exactly
//   (slerp(A q0 B, A q1 B, s) = A slerp(q0, q1, s) B), split so no segment turns past 90 degrees;
// - the values at the key times are the rig's own evaluation there, and the result must give
//   every frame's baked transform back by glTF's sampling (within 1e-6 of the height and 1e-6
//   radians), else the channel stays baked.
#pragma once
#include "core/anim/clip.h"
#include "core/export/baked_clip.h"
#include "core/rig/rig.h"

namespace rs {

// Fills baked.translation_keys and rotation_keys (one per exported joint, empty where baked)
// for a clip that bake_clip(rig, skeleton, clip, base) baked into `baked`.
void keep_keys(const Rig& rig, const ExportSkeleton& skeleton, const Clip& clip, const RigPose& base, BakedClip& baked);

}  // namespace rs
