// Binding a clip to a rig and sampling it (see sample_clip.h).
#include "core/anim/sample_clip.h"

#include <algorithm>
#include <cmath>

namespace rs {

BoundClip bind_clip(const Rig& rig, const Clip& clip) {
    BoundClip bound;
    for (const auto& [name, anim] : clip.controls) {
        const int c = rig.find_control(name);
        if (c < 0) {
            if (!anim.empty()) bound.unknown.push_back(name);
            continue;
        }
        for (int ch = 0; ch < kChannelCount; ++ch)
            if (!anim.channels[ch].empty()) bound.curves.push_back({&anim.channels[ch], c, ch});
        for (const auto& [attr, curve] : anim.attributes) {
            if (curve.empty()) continue;
            const int a = rig.find_attribute(c, attr);
            if (a < 0) {
                bound.unknown.push_back(name + "." + attr);
                continue;
            }
            const RigAttribute& at = rig.attributes[a];
            const bool stepped = at.unit == AttributeUnit::Toggle || at.unit == AttributeUnit::Choice;
            bound.curves.push_back({&curve, -1, -1, a, stepped, at.min, at.max});
        }
    }
    return bound;
}

void sample_bound_clip(const BoundClip& bound, float frame, RigPose& pose) {
    for (const BoundCurve& b : bound.curves) {
        if (b.attribute < 0) {
            ControlChannels& ch = pose.channels[b.control];
            float& v = b.channel < 3 ? ch.translate[b.channel] : ch.rotate[b.channel - 3];
            v = sample_curve(*b.curve, frame, v);
            continue;
        }
        float v;
        if (b.stepped) {
            // The value of the last key at or before the frame (the first key before it).
            const std::vector<AnimKey>& keys = b.curve->keys;
            auto it = std::upper_bound(keys.begin(), keys.end(), frame + 1e-4f,
                                       [](float f, const AnimKey& k) { return f < k.frame; });
            v = std::round(it == keys.begin() ? keys.front().value : std::prev(it)->value);
        } else {
            v = sample_curve(*b.curve, frame, pose.attributes[b.attribute]);
        }
        pose.attributes[b.attribute] = std::clamp(v, b.min, b.max);
    }
}

RigPose sample_clip(const Rig& rig, const Clip& clip, float frame, const RigPose& base) {
    RigPose pose = base;
    sample_bound_clip(bind_clip(rig, clip), frame, pose);
    return pose;
}

}  // namespace rs
