// Mirroring a pose across the character's X = 0 plane: each control takes its mirror
// partner's motion reflected (centre controls their own), for any control frames. With the
// controls' rest frames W and W' (W' the partner's), a control's channel matrix C is the world
// motion D = W C W^-1; its mirror is M D M (M negates X), which in the partner's frame is
// C' = W'^-1 M D M W'. For behaviour-mirrored frames this keeps rotation numbers and negates
// translations, as Maya's mirror does; attributes carry over unchanged.
#pragma once
#include "core/rig/rig.h"

#include <vector>

namespace rs {

// Index of each control's mirror partner (itself for centre controls), by name.
std::vector<int> control_partners(const Rig& rig);

RigPose mirror_pose(const Rig& rig, const RigPose& pose);

}  // namespace rs
