// Operations on whole poses that the pose tools share: blending one pose into another,
// resetting controls to rest, and applying a named (library or file) pose partially or
// mirrored. Plain functions of the rig and the poses; no state.
#pragma once
#include "core/pose/named_pose.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

// The pose `weight` of the way from `from` to `to` (weight clamped to [0, 1]; 0 gives `from`
// and 1 gives `to` exactly):
// - translations lerp;
// - rotations slerp along the shortest arc (the channels as quaternions in each control's
//   rotation order), read back as Euler angles nearest the lerp of the two triples, so 50% of
//   a 170 degree turn is 85 degrees about the same axis, whatever the order;
// - Degrees, Percent and Distance attributes lerp; Toggle and Choice attributes switch to
//   `to`'s value at weight >= 0.5.
RigPose blend_poses(const Rig& rig, const RigPose& from, const RigPose& to, float weight);

// Sets the listed controls to rest: channels zero, their attributes at their defaults.
// Indices out of range are ignored.
void reset_controls(const Rig& rig, RigPose& pose, const std::vector<int>& controls);

struct ApplyPoseOptions {
    float weight = 1.0f;  // 0..1: how much of the named pose to blend in
    bool mirror = false;  // apply it on the other side (mirror_pose of the resolved pose)
};

// `current` blended towards the named pose (controls it leaves out go towards rest, as a
// captured pose means). Unknown names and out-of-range values are InputErrors naming them
// and `source` (the file or the library entry).
RigPose apply_named_pose(const Rig& rig, const RigPose& current, const NamedPose& pose, const ApplyPoseOptions& options,
                         const std::string& source);

}  // namespace rs
