// Animation clips as FBX takes: per clip an AnimationStack with one AnimationLayer, and per
// exported joint two AnimationCurveNodes ("T" on Lcl Translation, "R" on Lcl Rotation in
// degrees, FBX's eEulerXYZ), each with one AnimationCurve per axis keyed at every frame.
// One-frame clips (the saved library poses) get one key at time 0, held (constant
// interpolation, as glTF's STEP); longer ones interpolate linearly, their Euler angles unwound
// from frame to frame so no key jumps by a turn.
#pragma once
#include "core/export/export_content.h"
#include "core/export/fbx_objects.h"

#include <vector>

namespace rs {

// Adds `clips` to `objects`, keyed on the joint Models `joint_models` (one per exported joint,
// the order of ExportSkeleton). Returns the longest clip's length in KTime (0 without clips).
int64_t add_fbx_takes(FbxObjects& objects, const std::vector<BakedClip>& clips, const std::vector<int64_t>& joint_models);

}  // namespace rs
