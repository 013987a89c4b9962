// Keys that come from other commands (see the "animation" section of document.h): a saved pose
// applied as keys at the current frame, and the IK/FK switch keyed with matching (Maya's
// "IK/FK match + key").
#include "core/document/document_pose_keys.h"

#include "core/anim/sample_clip.h"
#include "core/document/document.h"
#include "core/document/pose_commands.h"
#include "core/pose/pose_ops.h"
#include "core/rig/mirror_pose.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace rs {
namespace {

bool control_changed(const Rig& rig, const RigPose& a, const RigPose& b, int c) {
    bool changed = a.channels[c].translate != b.channels[c].translate || a.channels[c].rotate != b.channels[c].rotate;
    for (int at : rig.controls[c].attributes) changed = changed || a.attributes[at] != b.attributes[at];
    return changed;
}

}  // namespace

std::vector<int> pose_key_controls(const Rig& rig, const NamedPose& named, const Clip& clip, const RigPose& from,
                                   const RigPose& to, bool mirrored, const std::vector<int>* only) {
    const std::vector<int> partners = control_partners(rig);
    std::vector<int> out;
    for (int c = 0; c < int(rig.controls.size()); ++c) {
        if (only && std::find(only->begin(), only->end(), c) == only->end()) continue;
        const std::string& source = rig.controls[mirrored ? partners[c] : c].name;
        const auto anim = clip.controls.find(rig.controls[c].name);
        if (named.controls.count(source) || control_changed(rig, from, to, c) ||
            (anim != clip.controls.end() && !anim->second.empty()))
            out.push_back(c);
    }
    return out;
}

SwitchCurves switch_curves(const Rig& rig, const RigModule& limb, const RigPose& from, const RigPose& to, bool to_fk) {
    SwitchCurves out;
    std::vector<int> target;
    if (to_fk) target.assign(limb.limb.fk_controls.begin(), limb.limb.fk_controls.end());
    else target = {limb.limb.ik_control, limb.limb.pole_control};
    for (int c : target) {
        if (c < 0) continue;
        const RigControl& rc = rig.controls[c];
        for (int ch = 0; ch < kChannelCount; ++ch)
            if (is_rotate_channel(ch) ? rc.rotate : rc.translate) out.channels.insert({c, ch});
        out.attributes.insert(rc.attributes.begin(), rc.attributes.end());
    }
    for (int c = 0; c < int(rig.controls.size()); ++c)
        for (int ch = 0; ch < kChannelCount; ++ch) {
            const float a = ch < 3 ? from.channels[c].translate[ch] : from.channels[c].rotate[ch - 3];
            const float b = ch < 3 ? to.channels[c].translate[ch] : to.channels[c].rotate[ch - 3];
            if (a != b) out.channels.insert({c, ch});
        }
    for (int a = 0; a < int(rig.attributes.size()); ++a)
        if (from.attributes[a] != to.attributes[a]) out.attributes.insert(a);
    out.attributes.insert(limb.limb.ikfk);
    return out;
}

namespace {

AnimCurve& channel_curve(const Rig& rig, Clip& clip, int control, int channel) {
    return clip.controls[rig.controls[control].name].channels[channel];
}

AnimCurve& attribute_curve(const Rig& rig, Clip& clip, int attribute) {
    const RigAttribute& a = rig.attributes[attribute];
    return clip.controls[rig.controls[a.control].name].attributes[a.name];
}

std::string frame_text(float frame) { return std::to_string(int(std::lround(frame))); }

}  // namespace

void key_switch_curves(const Rig& rig, Clip& clip, const SwitchCurves& curves, const RigPose& pose, float frame,
                       bool only_missing, int switch_attribute, Interpolation interp) {
    for (const auto& [c, ch] : curves.channels)
        if (!only_missing || !channel_curve(rig, clip, c, ch).key_at(frame)) set_channel_key(rig, clip, pose, frame, c, ch, interp);
    for (int a : curves.attributes) {
        AnimCurve& curve = attribute_curve(rig, clip, a);
        if (a == switch_attribute) {
            const AnimKey* k = curve.key_at(frame);  // an older key here steps too, keeping its value
            curve.set_key(frame, k && only_missing ? k->value : pose.attributes[a], Interpolation::Stepped);
        } else if (!only_missing || !curve.key_at(frame)) {
            set_attribute_key(rig, clip, pose, frame, a, interp);
        }
    }
}

void Document::apply_library_pose_as_key(int index, bool mirrored, float weight, bool selected_only) {
    if (!rig_ || index < 0 || index >= int(scene_.project.library.size())) return;
    if (selected_only && control_selection_.empty()) return report("Select the controls that should take the pose", true);
    const KeyState before = key_start();
    const LibraryPose& entry = scene_.project.library[index];
    RigPose target = pose_from_names(entry.pose);
    if (mirrored) target = mirror_pose(*rig_, target);
    const RigPose blended = blend_poses(*rig_, pose_, target, weight);
    const RigPose next = selected_only ? with_controls_from(*rig_, pose_, blended, control_selection_) : blended;
    Clip& clip = *edit_clip();
    const std::vector<int> keyed =
        pose_key_controls(*rig_, entry.pose, clip, pose_, next, mirrored, selected_only ? &control_selection_ : nullptr);
    pose_ = next;
    set_keys(*rig_, clip, pose_, anim_.frame, keyed, anim_.interp);
    pose_changed();
    key_edit(before, "Applied pose '" + entry.name + "'" + (mirrored ? " mirrored" : "") + " as keys on " +
                         std::to_string(keyed.size()) + " control(s) at frame " + frame_text(anim_.frame));
}

bool Document::switch_ikfk_keyed() {
    const RigModule* limb = active_limb();
    if (!limb || limb->limb.ikfk < 0) {
        report("IK/FK switch: select a control of an arm or a leg", true);
        return false;
    }
    switch_limb_keyed(*limb, "");
    return true;
}

void Document::switch_limb_keyed(const RigModule& limb, const std::string& what) {
    if (!rig_ || limb.limb.ikfk < 0) return;
    const KeyState before = key_start();
    bool to_fk = false;
    const RigPose next = switched_ikfk(*rig_, pose_, limb, &to_fk);
    Clip& clip = *edit_clip();
    const float frame = anim_.frame, previous = frame - 1.0f;
    // The state on F - 1 as it is before the switch: the clip there over the current pose.
    RigPose held = pose_;
    sample_bound_clip(bind_clip(*rig_, clip), previous, held);
    const SwitchCurves curves = switch_curves(*rig_, limb, pose_, next, to_fk);
    key_switch_curves(*rig_, clip, curves, held, previous, true, limb.limb.ikfk, anim_.interp);
    key_switch_curves(*rig_, clip, curves, next, frame, false, limb.limb.ikfk, anim_.interp);
    pose_ = next;
    pose_changed();
    key_edit(before, limb.name + (to_fk ? " switched to FK (matched), keyed at frame " : " switched to IK (matched), keyed at frame ") +
                         frame_text(frame) + (what.empty() ? "" : ": " + what));
}

}  // namespace rs
