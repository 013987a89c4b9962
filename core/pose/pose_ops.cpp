// Pose blending, reset and application (see pose_ops.h).
#include "core/pose/pose_ops.h"

#include "core/rig/mirror_pose.h"

#include <algorithm>

namespace rs {
namespace {

// Slerp of the two channel rotations, read back in the control's order. The Euler triple is
// taken nearest the lerp of the triples, so small blends of large channel values (beyond
// 180 degrees) do not jump to another representation.
glm::vec3 blend_rotation(glm::vec3 a, glm::vec3 b, RotateOrder order, float w) {
    if (a == b) return a;  // exact: no round trip through a quaternion
    const glm::quat qa = euler_to_quat(a, order);
    glm::quat qb = euler_to_quat(b, order);
    if (glm::dot(qa, qb) < 0.0f) qb = -qb;  // q and -q are one rotation: take the short arc
    return quat_to_euler(glm::slerp(qa, qb, w), order, glm::mix(a, b, w));
}

bool switches(AttributeUnit unit) { return unit == AttributeUnit::Toggle || unit == AttributeUnit::Choice; }

}  // namespace

RigPose blend_poses(const Rig& rig, const RigPose& from, const RigPose& to, float weight) {
    if (!(weight > 0.0f)) return from;  // also NaN
    if (weight >= 1.0f) return to;
    RigPose out = from;
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        const ControlChannels &a = from.channels[c], &b = to.channels[c];
        out.channels[c].translate = glm::mix(a.translate, b.translate, weight);
        out.channels[c].rotate = blend_rotation(a.rotate, b.rotate, rig.controls[c].order, weight);
    }
    for (size_t i = 0; i < rig.attributes.size(); ++i)
        out.attributes[i] = switches(rig.attributes[i].unit) ? (weight >= 0.5f ? to.attributes[i] : from.attributes[i])
                                                             : from.attributes[i] + (to.attributes[i] - from.attributes[i]) * weight;
    return out;
}

void reset_controls(const Rig& rig, RigPose& pose, const std::vector<int>& controls) {
    for (int c : controls) {
        if (c < 0 || c >= int(rig.controls.size())) continue;
        pose.channels[c] = ControlChannels{};
        for (int a : rig.controls[c].attributes) pose.attributes[a] = rig.attributes[a].default_value;
    }
}

RigPose apply_named_pose(const Rig& rig, const RigPose& current, const NamedPose& pose, const ApplyPoseOptions& options,
                         const std::string& source) {
    RigPose target = resolve_pose(rig, pose, source);
    if (options.mirror) target = mirror_pose(rig, target);
    return blend_poses(rig, current, target, options.weight);
}

}  // namespace rs
