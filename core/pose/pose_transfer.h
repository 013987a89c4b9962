// Transferring a pose between two characters built from one template, by control names:
// rotations are kept (the controls' frames are oriented alike by the build), translations
// are scaled by the characters' height ratio (a foot raised by a tenth of the height stays a
// tenth), attributes are kept (Distance attributes are already in character heights) and
// clamped to the target's range. What the target lacks is skipped and reported.
#pragma once
#include "core/pose/named_pose.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

struct TransferReport {
    float scale = 1.0f;                           // to.height / from.height, applied to translations
    std::vector<std::string> missing_controls;    // pose controls the target has not (skipped)
    std::vector<std::string> missing_attributes;  // "CONTROL.attribute" the target has not (skipped)
    std::vector<std::string> clamped;             // "CONTROL.attribute: 200 -> 180"
};

NamedPose transfer_pose(const NamedPose& pose, const Rig& from, const Rig& to, TransferReport* report = nullptr);

}  // namespace rs
