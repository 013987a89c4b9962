#include "core/rig/mirror_pose.h"

#include "core/base/names.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rs {

std::vector<int> control_partners(const Rig& rig) {
    std::vector<int> partner(rig.controls.size());
    for (size_t i = 0; i < rig.controls.size(); ++i) {
        const int p = rig.find_control(mirror_name(rig.controls[i].name));
        partner[i] = p >= 0 ? p : int(i);
    }
    return partner;
}

RigPose mirror_pose(const Rig& rig, const RigPose& pose) {
    const glm::mat4 m = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
    const std::vector<int> partner = control_partners(rig);
    RigPose out = pose;
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        const int p = partner[c];
        const ControlChannels& ch = pose.channels[c];
        ControlChannels& o = out.channels[p];
        if (ch.translate == glm::vec3(0.0f) && ch.rotate == glm::vec3(0.0f)) {
            o = ch;  // rest mirrors to rest exactly (the product below leaves float noise)
        } else {
            const glm::mat4& w = rig.nodes[rig.controls[c].node].rest;
            const glm::mat4& wp = rig.nodes[rig.controls[p].node].rest;
            glm::mat4 local = glm::mat4_cast(euler_to_quat(ch.rotate, rig.controls[c].order));
            local[3] = glm::vec4(ch.translate, 1.0f);
            const glm::mat4 mirrored = glm::inverse(wp) * m * (w * local * glm::inverse(w)) * m * wp;
            o.translate = glm::vec3(mirrored[3]);
            o.rotate = quat_to_euler(glm::quat_cast(glm::mat3(mirrored)), rig.controls[p].order, ch.rotate);
        }
        // Attributes follow their control to the partner.
        const auto& from = rig.controls[c].attributes;
        const auto& to = rig.controls[p].attributes;
        for (size_t k = 0; k < from.size() && k < to.size(); ++k) out.attributes[to[k]] = pose.attributes[from[k]];
    }
    return out;
}

}  // namespace rs
