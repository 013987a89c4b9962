// Key editing (see key_ops.h).
#include "core/anim/key_ops.h"

#include "core/rig/mirror_pose.h"

#include <algorithm>

namespace rs {
namespace {

bool is_switch(const RigAttribute& a) { return a.unit == AttributeUnit::Toggle || a.unit == AttributeUnit::Choice; }

float channel_value(const ControlChannels& ch, int channel) {
    return channel < 3 ? ch.translate[channel] : ch.rotate[channel - 3];
}

void key_channel(ControlAnim& anim, int channel, float frame, float value, Interpolation interp) {
    anim.channels[channel].set_key(frame, value, interp);
    if (is_rotate_channel(channel)) unwrap_angles(anim.channels[channel]);
}

bool listed(const std::vector<std::string>& controls, const std::string& name) {
    return controls.empty() || std::find(controls.begin(), controls.end(), name) != controls.end();
}

// Calls f(curve, is_rotation) on every curve of the listed controls.
template <class F>
void for_each_curve(Clip& clip, const std::vector<std::string>& controls, F f) {
    for (auto& [name, anim] : clip.controls) {
        if (!listed(controls, name)) continue;
        for (int c = 0; c < kChannelCount; ++c) f(anim.channels[c], is_rotate_channel(c));
        for (auto& [attr, curve] : anim.attributes) f(curve, false);
    }
}

}  // namespace

void set_channel_key(const Rig& rig, Clip& clip, const RigPose& pose, float frame, int control, int channel,
                     Interpolation interp) {
    if (control < 0 || control >= int(rig.controls.size()) || channel < 0 || channel >= kChannelCount) return;
    key_channel(clip.controls[rig.controls[control].name], channel, frame, channel_value(pose.channels[control], channel),
                interp);
}

void set_attribute_key(const Rig& rig, Clip& clip, const RigPose& pose, float frame, int attribute, Interpolation interp) {
    if (attribute < 0 || attribute >= int(rig.attributes.size())) return;
    const RigAttribute& at = rig.attributes[attribute];
    clip.controls[rig.controls[at.control].name].attributes[at.name].set_key(
        frame, pose.attributes[attribute], is_switch(at) ? Interpolation::Stepped : interp);
}

void set_keys(const Rig& rig, Clip& clip, const RigPose& pose, float frame, const std::vector<int>& controls,
              Interpolation interp) {
    for (int c : controls) {
        if (c < 0 || c >= int(rig.controls.size())) continue;
        const RigControl& rc = rig.controls[c];
        for (int ch = 0; ch < kChannelCount; ++ch)
            if (is_rotate_channel(ch) ? rc.rotate : rc.translate) set_channel_key(rig, clip, pose, frame, c, ch, interp);
        for (int a : rc.attributes) set_attribute_key(rig, clip, pose, frame, a, interp);
    }
}

void set_keys_on_all(const Rig& rig, Clip& clip, const RigPose& pose, float frame, Interpolation interp) {
    std::vector<int> all(rig.controls.size());
    for (size_t c = 0; c < all.size(); ++c) all[c] = int(c);
    set_keys(rig, clip, pose, frame, all, interp);
}

int delete_keys(Clip& clip, float frame, const std::vector<std::string>& controls) {
    int removed = 0;
    for_each_curve(clip, controls, [&](AnimCurve& curve, bool) { removed += curve.remove_key(frame) ? 1 : 0; });
    return removed;
}

int move_keys(Clip& clip, float from, float to, const std::vector<std::string>& controls) {
    int moved = 0;
    for_each_curve(clip, controls, [&](AnimCurve& curve, bool rotation) {
        const AnimKey* k = curve.key_at(from);
        if (!k) return;
        const AnimKey key = *k;
        curve.remove_key(from);
        curve.set_key(to, key.value, key.interp);
        if (rotation) unwrap_angles(curve);
        ++moved;
    });
    return moved;
}

CopiedKeys copy_keys(const Clip& clip, float frame, const std::vector<std::string>& controls) {
    CopiedKeys out;
    for (const auto& [name, anim] : clip.controls) {
        if (!listed(controls, name)) continue;
        CopiedControl copied;
        bool any = false;
        for (int c = 0; c < kChannelCount; ++c)
            if (const AnimKey* k = anim.channels[c].key_at(frame)) copied.channels[c] = *k, any = true;
        for (const auto& [attr, curve] : anim.attributes)
            if (const AnimKey* k = curve.key_at(frame)) copied.attributes[attr] = *k, any = true;
        if (any) out.controls[name] = copied;
    }
    return out;
}

void paste_keys(const Rig& rig, Clip& clip, const CopiedKeys& keys, float frame, bool mirrored) {
    // The copied values as a pose (unkeyed channels at rest), mirrored when asked.
    RigPose pose = rest_pose(rig);
    std::vector<std::pair<int, const CopiedControl*>> sources;
    for (const auto& [name, copied] : keys.controls) {
        const int c = rig.find_control(name);
        if (c < 0) continue;
        sources.push_back({c, &copied});
        for (int ch = 0; ch < kChannelCount; ++ch)
            if (copied.channels[ch]) (ch < 3 ? pose.channels[c].translate[ch] : pose.channels[c].rotate[ch - 3]) = copied.channels[ch]->value;
        for (const auto& [attr, k] : copied.attributes)
            if (const int a = rig.find_attribute(c, attr); a >= 0) pose.attributes[a] = k.value;
    }
    std::vector<int> partners;
    if (mirrored) {
        pose = mirror_pose(rig, pose);
        partners = control_partners(rig);
    }
    for (const auto& [c, copied] : sources) {
        const int target = mirrored ? partners[c] : c;
        for (int ch = 0; ch < kChannelCount; ++ch)
            if (copied->channels[ch]) set_channel_key(rig, clip, pose, frame, target, ch, copied->channels[ch]->interp);
        for (const auto& [attr, k] : copied->attributes)
            set_attribute_key(rig, clip, pose, frame, rig.find_attribute(target, attr), k.interp);
    }
}

}  // namespace rs
