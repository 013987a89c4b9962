// The logic of the Document's keys from other commands (document_pose_keys.cpp: a saved pose
// applied as keys, the IK/FK switch keyed with matching) as plain functions of the rig, the
// clip and the poses; the Document's methods add the undo step and the report.
#pragma once
#include "core/anim/clip.h"
#include "core/pose/named_pose.h"
#include "core/rig/rig.h"

#include <set>
#include <utility>
#include <vector>

namespace rs {

// The controls a saved pose sets when applied (from `from` to `to`): those it names (a mirrored
// pose lands on their partners), those whose values changed, and those the clip animates
// (without a key on this frame their curves would override the pose). `only`, when given,
// limits them (Selected controls only).
std::vector<int> pose_key_controls(const Rig& rig, const NamedPose& named, const Clip& clip, const RigPose& from,
                                   const RigPose& to, bool mirrored, const std::vector<int>* only);

// The curves a keyed IK/FK switch of `limb` (from `from` to the matched `to`) keys: every
// channel and attribute of the controls of the mode it goes to, and every other channel or
// attribute the matching changed (the switch attribute, a leg's toe lift).
struct SwitchCurves {
    std::set<std::pair<int, int>> channels;  // (control, channel 0..5)
    std::set<int> attributes;
};
SwitchCurves switch_curves(const Rig& rig, const RigModule& limb, const RigPose& from, const RigPose& to, bool to_fk);

// Keys the curves with `pose` at `frame`; with `only_missing`, just the curves with no key
// there. The key of `switch_attribute` is stepped (an older one there keeps its value), so the
// mode changes on the frame, not between frames.
void key_switch_curves(const Rig& rig, Clip& clip, const SwitchCurves& curves, const RigPose& pose, float frame,
                       bool only_missing, int switch_attribute, Interpolation interp);

}  // namespace rs
