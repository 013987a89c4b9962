#include "core/pose/control_space.h"

namespace rs {

glm::quat control_space_rotation(const Rig& rig, const RigPose& pose, const RigState& state, int control) {
    const RigControl& c = rig.controls[control];
    const glm::quat world = glm::normalize(glm::quat_cast(glm::mat3(state.world[c.node])));
    const glm::quat channels = euler_to_quat(pose.channels[control].rotate, c.order);
    const glm::quat driven = euler_to_quat(state.driven[c.node], RotateOrder::YXZ);  // as evaluation applies it
    return glm::normalize(world * glm::inverse(channels * driven));
}

glm::vec3 translate_by(const glm::quat& space, const glm::vec3& start_translate, const glm::vec3& world_delta) {
    return start_translate + glm::inverse(space) * world_delta;
}

glm::vec3 rotate_by(const glm::quat& space, const RigControl& control, const glm::vec3& start_rotate,
                    const glm::vec3& axis, float degrees) {
    // R' = S^-1 * turn * S * R: the world turn seen from the channels' own frame.
    const glm::quat turn = glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
    const glm::quat r = glm::inverse(space) * turn * space * euler_to_quat(start_rotate, control.order);
    return quat_to_euler(r, control.order, start_rotate);
}

}  // namespace rs
