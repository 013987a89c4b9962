// The Document's animation commands (see document_anim.h and the "animation" section of
// document.h).
#include "core/document/document.h"

#include "core/anim/curve_edit.h"
#include "core/anim/sample_clip.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_skinning.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {
namespace {

bool same_curve(const AnimCurve& a, const AnimCurve& b) {
    if (a.keys.size() != b.keys.size()) return false;
    for (size_t i = 0; i < a.keys.size(); ++i)
        if (a.keys[i].frame != b.keys[i].frame || a.keys[i].value != b.keys[i].value || a.keys[i].interp != b.keys[i].interp)
            return false;
    return true;
}

bool same_anim(const ControlAnim& a, const ControlAnim& b) {
    for (int c = 0; c < kChannelCount; ++c)
        if (!same_curve(a.channels[c], b.channels[c])) return false;
    if (a.attributes.size() != b.attributes.size()) return false;
    for (auto ia = a.attributes.begin(), ib = b.attributes.begin(); ia != a.attributes.end(); ++ia, ++ib)
        if (ia->first != ib->first || !same_curve(ia->second, ib->second)) return false;
    return true;
}

// The controls whose channels or attributes differ between two poses.
std::vector<int> changed_controls(const Rig& rig, const RigPose& a, const RigPose& b) {
    std::vector<int> out;
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        bool changed = a.channels[c].translate != b.channels[c].translate || a.channels[c].rotate != b.channels[c].rotate;
        for (int at : rig.controls[c].attributes) changed = changed || a.attributes[at] != b.attributes[at];
        if (changed) out.push_back(int(c));
    }
    return out;
}

}  // namespace

bool same_clips(const std::vector<Clip>& a, const std::vector<Clip>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        const Clip &x = a[i], &y = b[i];
        if (x.name != y.name || x.fps != y.fps || x.start != y.start || x.end != y.end || x.controls.size() != y.controls.size())
            return false;
        for (auto ix = x.controls.begin(), iy = y.controls.begin(); ix != x.controls.end(); ++ix, ++iy)
            if (ix->first != iy->first || !same_anim(ix->second, iy->second)) return false;
    }
    return true;
}

const Clip* Document::clip() const {
    return anim_.clip >= 0 && anim_.clip < int(scene_.project.clips.size()) ? &scene_.project.clips[anim_.clip] : nullptr;
}

void Document::note_rig_step(bool key) {
    anim_.undo_is_key.push_back(key);
    anim_.redo_is_key.clear();
    pose_history_.clear_redo();
    anim_.history.clear_redo();
}

KeyState Document::key_start() {
    end_pose_edit();  // a drag still open is its own step, before this one
    end_key_drag();
    return {scene_.project.clips, pose_};
}

void Document::key_edit(const KeyState& before, const std::string& what) {
    ++revisions_.animation;  // the ghosts of other frames (core/document/onion_skin.h)
    if (anim_.history.push(before, KeyState{scene_.project.clips, pose_})) {
        note_rig_step(true);
        dirty_ = true;
        autosaved_ = false;
    }
    report(what);
}

Clip* Document::edit_clip() {
    if (!clip()) {
        if (scene_.project.clips.empty()) scene_.project.clips.push_back(Clip{});
        anim_.clip = 0;
    }
    return &scene_.project.clips[anim_.clip];
}

std::vector<std::string> Document::selected_control_names() const {
    std::vector<std::string> names;
    if (rig_)
        for (int c : control_selection_) names.push_back(rig_->controls[c].name);
    return names;
}

bool Document::add_clip(const std::string& name, int fps, int start, int end) {
    std::vector<Clip>& clips = scene_.project.clips;
    if (const std::string problem = clip_name_problem(name); !problem.empty()) {
        report("New clip: " + problem, true);
        return false;
    }
    if (!valid_fps(fps) || end < start) {
        report("A clip needs 24, 30 or 60 fps and a range that ends after it starts", true);
        return false;
    }
    const KeyState before{clips, pose_};
    Clip c;
    c.name = name, c.fps = fps, c.start = start, c.end = end;
    clips.push_back(std::move(c));
    anim_.clip = int(clips.size()) - 1;
    anim_.frame = float(start);
    key_edit(before, "Added the clip '" + name + "'");
    return true;
}

bool Document::remove_clip(int index) {
    if (index < 0 || index >= int(scene_.project.clips.size())) return false;
    const KeyState before = key_start();
    const std::string name = scene_.project.clips[index].name;
    scene_.project.clips.erase(scene_.project.clips.begin() + index);
    anim_.clip = std::min(anim_.clip, int(scene_.project.clips.size()) - 1);
    key_edit(before, "Removed the clip '" + name + "'");
    return true;
}

void Document::set_current_clip(int index) {
    if (index < 0 || index >= int(scene_.project.clips.size())) return;
    anim_.clip = index;
    ++revisions_.animation;
    set_frame(std::clamp(anim_.frame, float(clip()->start), float(clip()->end)));
}

bool Document::set_clip_range(int start, int end) {
    if (!clip() || end < start) return false;
    const KeyState before = key_start();
    edit_clip()->start = start, edit_clip()->end = end;
    key_edit(before, "Clip range " + std::to_string(start) + " to " + std::to_string(end));
    return true;
}

bool Document::set_clip_fps(int fps) {
    if (!clip() || !valid_fps(fps)) return false;
    const KeyState before = key_start();
    edit_clip()->fps = fps;
    key_edit(before, "Clip at " + std::to_string(fps) + " fps");
    return true;
}

// The current clip sampled at `frame` into `pose`: keyed controls take their curves, the others
// keep their values.
void Document::sample_current_clip(float frame, RigPose& pose) const {
    if (rig_ && clip()) sample_bound_clip(bind_clip(*rig_, *clip()), frame, pose);
}

void Document::set_frame(float frame) {
    if (!std::isfinite(frame)) return;
    end_pose_edit();
    anim_.frame = frame;
    if (!rig_ || !clip()) return;
    sample_current_clip(frame, pose_);
    pose_changed(true);
}

std::vector<glm::mat4> Document::skin_matrices_at(float frame) const {
    if (!rig_) return {};
    RigPose pose = pose_;
    sample_current_clip(frame, pose);
    RigState state;
    state.resize(*rig_);
    evaluate(*rig_, pose, state, teach_.options());
    std::vector<glm::mat4> out(rig_->skeleton.joints.size());
    rig_skinning_matrices(*rig_, state, inverse_bind_, out);
    return out;
}

void Document::key_selected() {
    if (!rig_) return;
    if (control_selection_.empty()) return report("Set key: select the controls to key (or key every control)", true);
    const KeyState before = key_start();
    set_keys(*rig_, *edit_clip(), pose_, anim_.frame, control_selection_, anim_.interp);
    key_edit(before, "Keyed " + std::to_string(control_selection_.size()) + " control(s) at frame " +
                         std::to_string(int(std::lround(anim_.frame))));
}

void Document::key_all() {
    if (!rig_) return;
    const KeyState before = key_start();
    set_keys_on_all(*rig_, *edit_clip(), pose_, anim_.frame, anim_.interp);
    key_edit(before, "Keyed every control at frame " + std::to_string(int(std::lround(anim_.frame))));
}

void Document::key_channel(int control, int channel) {
    if (!rig_ || control < 0 || control >= int(rig_->controls.size())) return;
    const KeyState before = key_start();
    set_channel_key(*rig_, *edit_clip(), pose_, anim_.frame, control, channel, anim_.interp);
    key_edit(before, "Keyed " + rig_->controls[control].name + "." + channel_name(channel));
}

void Document::key_attribute(int attribute) {
    if (!rig_ || attribute < 0 || attribute >= int(rig_->attributes.size())) return;
    const KeyState before = key_start();
    set_attribute_key(*rig_, *edit_clip(), pose_, anim_.frame, attribute, anim_.interp);
    const RigAttribute& a = rig_->attributes[attribute];
    key_edit(before, "Keyed " + rig_->controls[a.control].name + "." + a.name);
}

void Document::auto_key_edit(const RigPose& start) {
    const KeyState before{scene_.project.clips, start};
    set_keys(*rig_, *edit_clip(), pose_, anim_.frame, changed_controls(*rig_, start, pose_), anim_.interp);
    key_edit(before, "Auto-key at frame " + std::to_string(int(std::lround(anim_.frame))));
}

int Document::delete_keys_here() {
    if (!rig_ || !clip()) return 0;
    const KeyState before = key_start();
    const int n = delete_keys(*edit_clip(), anim_.frame, selected_control_names());
    if (n) key_edit(before, "Deleted " + std::to_string(n) + " key(s)");
    return n;
}

int Document::move_keys(float from, float to) {
    if (!rig_ || !clip() || from == to) return 0;
    const KeyState before = key_start();
    const int n = rs::move_keys(*edit_clip(), from, to, selected_control_names());
    if (n) key_edit(before, "Moved " + std::to_string(n) + " key(s) to frame " + std::to_string(int(std::lround(to))));
    return n;
}

void Document::copy_keys() {
    if (!clip()) return;
    anim_.clipboard = rs::copy_keys(*clip(), anim_.frame, selected_control_names());
    report("Copied the keys of " + std::to_string(anim_.clipboard.controls.size()) + " control(s)");
}

void Document::paste_keys(bool mirrored) {
    if (!rig_ || anim_.clipboard.empty()) return;
    const KeyState before = key_start();
    rs::paste_keys(*rig_, *edit_clip(), anim_.clipboard, anim_.frame, mirrored);
    sample_current_clip(anim_.frame, pose_);
    pose_changed();
    key_edit(before, mirrored ? "Pasted the keys mirrored" : "Pasted the keys");
}

void Document::set_auto_key(bool on) {
    end_pose_edit();
    anim_.auto_key = on;
    report(on ? "Auto-key on: pose edits key the controls they change" : "Auto-key off");
}

void Document::set_playing(bool on) {
    end_pose_edit();
    anim_.playing = on && clip();
}

void Document::advance(double seconds) {
    const Clip* c = clip();
    if (!anim_.playing || !c || !(seconds > 0.0)) return;
    double frame = anim_.frame + seconds * c->fps;
    const double length = c->end - c->start + 1;  // the last frame shows for a frame before the loop
    if (frame >= c->end + (anim_.loop ? 1.0 : 0.0)) {
        if (anim_.loop) frame = c->start + std::fmod(frame - c->start, length);
        else frame = c->end, anim_.playing = false;
    }
    if (frame < c->start) frame = c->start;
    set_frame(float(frame));
}

void Document::step_frame(int direction) {
    const Clip* c = clip();
    float f = std::round(anim_.frame) + float(direction);
    if (c && f > c->end) f = float(c->start);
    if (c && f < c->start) f = float(c->end);
    set_frame(f);
}

std::vector<float> Document::selected_keyed_frames() const {
    return clip() ? keyed_frames(*clip(), selected_control_names()) : std::vector<float>{};
}

void Document::step_key(int direction) {
    const std::vector<float> frames = selected_keyed_frames();
    if (frames.empty()) return;
    const float now = anim_.frame;
    if (direction > 0) {
        auto it = std::upper_bound(frames.begin(), frames.end(), now + 1e-4f);
        set_frame(it == frames.end() ? frames.front() : *it);
    } else {
        auto it = std::lower_bound(frames.begin(), frames.end(), now - 1e-4f);
        set_frame(it == frames.begin() ? frames.back() : *std::prev(it));
    }
}

int Document::move_control_keys(const std::string& control, float from, float to) {
    if (!rig_ || !clip() || from == to) return 0;
    const KeyState before = key_start();
    const int n = rs::move_keys(*edit_clip(), from, to, {control});
    if (n) key_edit(before, "Moved " + std::to_string(n) + " key(s) of " + control + " to frame " + std::to_string(int(std::lround(to))));
    return n;
}

bool Document::set_key(int control, int channel, float old_frame, float new_frame, float value) {
    const Clip* c = clip();
    if (!rig_ || !c || control < 0 || control >= int(rig_->controls.size()) || channel < 0 || channel >= kChannelCount)
        return false;
    const std::string& name = rig_->controls[control].name;
    const auto anim = c->controls.find(name);
    std::string why;
    if (anim == c->controls.end()) why = "no key on that frame";
    else if (new_frame != old_frame && new_frame != std::round(new_frame)) why = "keys move by whole frames";
    AnimCurve curve = anim == c->controls.end() ? AnimCurve{} : anim->second.channels[channel];
    if (why.empty()) move_curve_key(curve, old_frame, new_frame, value, float(c->start), float(c->end), &why);  // sets why when refused
    if (!why.empty()) {
        report("Key not moved: " + name + "." + channel_name(channel) + ": " + why, true);
        return false;
    }
    const bool live = anim_.drag_start.has_value();
    const KeyState before = live ? KeyState{} : key_start();
    edit_clip()->controls[name].channels[channel] = std::move(curve);
    sample_current_clip(anim_.frame, pose_);
    pose_changed();  // also the ghosts' revision
    char what[160];
    std::snprintf(what, sizeof what, "Key %s.%s at frame %d: %.4g", name.c_str(), channel_name(channel),
                  int(std::lround(new_frame)), value);
    if (live) anim_.drag_what = what;
    else key_edit(before, what);
    return true;
}

void Document::begin_key_drag() {
    if (anim_.drag_start) return;
    anim_.drag_start = key_start();
    anim_.drag_what.clear();
}

void Document::end_key_drag() {
    if (!anim_.drag_start) return;
    const KeyState before = std::move(*anim_.drag_start);
    anim_.drag_start.reset();
    if (!anim_.drag_what.empty()) key_edit(before, anim_.drag_what);
}

}  // namespace rs
