// The logic of the document's posing commands as plain functions of a rig and its poses;
// Document's methods add the undo step, the selection and the report around them.
#pragma once
#include "core/pose/named_pose.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

// The limb module (with IK) a control switches: its own module, or for a hand's control the
// arm (or front leg) on its side. nullptr when there is none.
const RigModule* limb_of_control(const Rig& rig, int control);

// The pose with `limb` switched to the other mode, the other mode's controls placed first so
// no joint moves. `to_fk` says which way it went.
RigPose switched_ikfk(const Rig& rig, const RigPose& pose, const RigModule& limb, bool* to_fk);

// `pose` with the channels and attributes of `controls` taken from `other`.
RigPose with_controls_from(const Rig& rig, const RigPose& pose, const RigPose& other, const std::vector<int>& controls);

// `name` (or "pose"), with " 2", " 3"... appended while the library already has it.
std::string unique_pose_name(const std::vector<LibraryPose>& library, const std::string& name);

// The library entries Import... adds: a pose file's pose (named after the file), or another
// character's project: its current pose ("current") and its library, transferred to `rig` by
// control names (translations scaled by the heights, thumbnails dropped, names suffixed with
// " (PROJECT)"). `message` gets the line to report. InputError on a bad file.
std::vector<LibraryPose> read_library_poses(const Rig& rig, const std::string& path, std::string* message);

}  // namespace rs
