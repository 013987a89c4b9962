// Pose transfer by control names (see pose_transfer.h).
#include "core/pose/pose_transfer.h"

#include <algorithm>
#include <cstdio>

namespace rs {
namespace {

std::string clamp_note(const std::string& name, float from, float to) {
    char text[64];
    std::snprintf(text, sizeof text, ": %g -> %g", from, to);
    return name + text;
}

}  // namespace

NamedPose transfer_pose(const NamedPose& pose, const Rig& from, const Rig& to, TransferReport* report) {
    TransferReport local;
    TransferReport& r = report ? *report : local;
    r = TransferReport{};
    r.scale = from.height > 0.0f ? to.height / from.height : 1.0f;
    NamedPose out;
    for (const auto& [name, channels] : pose.controls) {
        const int c = to.find_control(name);
        if (c < 0) {
            r.missing_controls.push_back(name);
            continue;
        }
        NamedControlPose& o = out.controls[name];
        o.rotate = channels.rotate;
        o.translate = channels.translate * r.scale;
        for (const auto& [attr, value] : channels.attributes) {
            const int a = to.find_attribute(c, attr);
            if (a < 0) {
                r.missing_attributes.push_back(name + "." + attr);
                continue;
            }
            const RigAttribute& ra = to.attributes[a];
            const float v = std::clamp(value, ra.min, ra.max);
            if (v != value) r.clamped.push_back(clamp_note(name + "." + attr, value, v));
            o.attributes[attr] = v;
        }
    }
    return out;
}

}  // namespace rs
