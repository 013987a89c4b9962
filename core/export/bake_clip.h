// Baking a clip (core/anim) into the export's joint transforms, frame by frame: sample the clip
// over a base pose, evaluate the rig, read each exported joint relative to its exported parent.
// The clip is bound once and the state allocated once, so a frame costs one evaluation.
#pragma once
#include "core/anim/clip.h"
#include "core/export/baked_clip.h"
#include "core/rig/rig.h"

namespace rs {

// Frames clip.start..clip.end (each one), controls without keys as in `base`.
BakedClip bake_clip(const Rig& rig, const ExportSkeleton& skeleton, const Clip& clip, const RigPose& base);

}  // namespace rs
