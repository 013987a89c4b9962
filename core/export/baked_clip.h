// An animation clip as an export carries it: baked at the clip's fps into one local translation
// and rotation per exported joint per frame (the deform skeleton of export_skeleton.h), so any
// engine plays what the control rig did (IK feet, foot roll, spline spine) without the rig.
#pragma once
#include "core/export/export_skeleton.h"

#include <string>
#include <vector>

namespace rs {

struct BakedClip {
    std::string name;
    int fps = 24;
    std::vector<LocalPose> frames;  // frame k at time k / fps seconds, one transform per exported joint
};

}  // namespace rs
