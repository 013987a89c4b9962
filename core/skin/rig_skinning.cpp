#include "core/skin/rig_skinning.h"

#include "core/skin/rig_binding.h"

#include <cassert>

namespace rs {

void joint_worlds(const Rig& rig, const RigState& state, std::span<glm::mat4> out) {
    assert(out.size() == rig.skeleton.joints.size());
    for (size_t j = 0; j < out.size(); ++j) out[j] = joint_world(rig, state, int(j));
}

void rig_skinning_matrices(const Rig& rig, const RigState& state, std::span<const glm::mat4> inverse_bind,
                           std::span<glm::mat4> out) {
    assert(inverse_bind.size() == out.size() && out.size() == rig.skeleton.joints.size());
    for (size_t j = 0; j < out.size(); ++j) out[j] = joint_world(rig, state, int(j)) * inverse_bind[j];
}

std::vector<glm::mat4> rig_skinning_matrices(const Rig& rig, const RigState& state) {
    const std::vector<glm::mat4> inverse_bind = inverse_bind_matrices(rig.skeleton);
    std::vector<glm::mat4> out(inverse_bind.size());
    rig_skinning_matrices(rig, state, inverse_bind, out);
    return out;
}

}  // namespace rs
