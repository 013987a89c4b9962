// Where a control's channels act, so the manipulators can turn a drag in the world into
// channel values. Evaluation makes world = space * T(translate) * R(rotate) * D(driven) for
// every control node (FK, space-switched, pivoted), so the space's rotation is
// world_rotation * inverse(R * D); a translate channel step t moves the control by
// rotation(space) * t in the world.
#pragma once
#include "core/rig/rig.h"

namespace rs {

// The rotation of the frame the control's channels are expressed in (after evaluation).
glm::quat control_space_rotation(const Rig& rig, const RigPose& pose, const RigState& state, int control);

// Channels after moving the control by `world_delta` (metres, world axes) from `start`.
glm::vec3 translate_by(const glm::quat& space, const glm::vec3& start_translate, const glm::vec3& world_delta);

// Rotate channels after turning the control by `degrees` about the world `axis` from the
// `start` channels (Euler angles kept continuous with them).
glm::vec3 rotate_by(const glm::quat& space, const RigControl& control, const glm::vec3& start_rotate,
                    const glm::vec3& axis, float degrees);

}  // namespace rs
