#include "core/document/ikfk_grab.h"

#include <algorithm>

namespace rs {

const RigModule* limb_owning_control(const Rig& rig, int control) {
    if (control < 0) return nullptr;
    for (const RigModule& m : rig.modules) {
        if (!m.has_ik() || m.limb.ikfk < 0) continue;
        const LimbRoles& r = m.limb;
        if (control == r.ik_control || control == r.pole_control) return &m;
        if (std::find(r.fk_controls.begin(), r.fk_controls.end(), control) != r.fk_controls.end()) return &m;
    }
    return nullptr;
}

LimbMode control_limb_mode(const Rig& rig, int control) {
    const RigModule* m = limb_owning_control(rig, control);
    if (!m) return LimbMode::None;
    return control == m->limb.ik_control || control == m->limb.pole_control ? LimbMode::Ik : LimbMode::Fk;
}

LimbMode limb_mode(const RigPose& pose, const RigModule& limb) {
    if (limb.limb.ikfk < 0 || limb.limb.ikfk >= int(pose.attributes.size())) return LimbMode::None;
    return pose.attributes[limb.limb.ikfk] > 50.0f ? LimbMode::Ik : LimbMode::Fk;
}

bool control_inactive(const Rig& rig, const RigPose& pose, int control) {
    const RigModule* m = limb_owning_control(rig, control);
    return m && control_limb_mode(rig, control) != limb_mode(pose, *m);
}

std::vector<bool> inactive_controls(const Rig& rig, const RigPose& pose) {
    std::vector<bool> out(rig.controls.size(), false);
    for (const RigModule& m : rig.modules) {
        if (!m.has_ik() || m.limb.ikfk < 0) continue;
        const LimbMode mode = limb_mode(pose, m);
        for (int c : {m.limb.ik_control, m.limb.pole_control})
            if (c >= 0) out[c] = mode != LimbMode::Ik;
        for (int c : m.limb.fk_controls)
            if (c >= 0) out[c] = mode != LimbMode::Fk;
    }
    return out;
}

}  // namespace rs
