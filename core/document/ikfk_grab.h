// Which controls of an IK/FK limb do something right now (issue #17): the IK control and the
// pole act only in IK, the FK controls only in FK. The inactive side is drawn dimmed (or hidden),
// and grabbing one of its controls switches its limb, matched, as mGear's and Auto-Rig Pro's rigs
// offer. Every other control (settings, hands, spine...) is always active.
#pragma once
#include "core/rig/rig.h"

#include <vector>

namespace rs {

enum class LimbMode { None, Ik, Fk };

// The mode of its limb a control belongs to: Ik for a limb's IK control and pole, Fk for its FK
// controls, None for any other control.
LimbMode control_limb_mode(const Rig& rig, int control);

// The limb module whose IK or FK control `control` is, or nullptr.
const RigModule* limb_owning_control(const Rig& rig, int control);

// The mode a limb is in (its ikFk attribute: above 50% is IK).
LimbMode limb_mode(const RigPose& pose, const RigModule& limb);

// True when `control` belongs to the mode its limb is not in: moving it would do nothing.
bool control_inactive(const Rig& rig, const RigPose& pose, int control);

// control_inactive for every control (one look-up table per frame for drawing and picking).
std::vector<bool> inactive_controls(const Rig& rig, const RigPose& pose);

}  // namespace rs
