// Pose files: {"controls": {"NAME": {"translate": [x, y, z], "rotate": [x, y, z],
// "attributes": {"NAME": value}}}}: the controls' own channels, zero at rest, translations in
// the character's units, rotations in degrees. Unknown names and out-of-range values are
// errors naming them; controls the file leaves out stay at rest.
#pragma once
#include "core/rig/rig.h"

#include <string>

namespace rs {

RigPose load_pose(const Rig& rig, const std::string& path);  // InputError on bad input
// Writes the controls that differ from rest, atomically.
void save_pose(const Rig& rig, const RigPose& pose, const std::string& path);

}  // namespace rs
