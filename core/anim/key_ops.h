// Editing a clip's keys: set keys from a pose (on controls, every control, one channel or one
// attribute), delete and move the keys on a frame, copy them and paste them, also mirrored onto
// the other side (core/rig/mirror_pose). Plain functions of the rig, the clip and the pose; the
// document wraps them in undoable commands.
#pragma once
#include "core/anim/clip.h"
#include "core/rig/rig.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rs {

// Keys every channel the control has (translate when it translates, rotate when it rotates)
// and every custom attribute of the listed controls at `frame`, with their values in `pose`.
// Toggles and choices are keyed stepped whatever `interp` says. Rotation curves are unwrapped
// (unwrap_angles) so they take the short way. Indices out of range are ignored.
void set_keys(const Rig& rig, Clip& clip, const RigPose& pose, float frame, const std::vector<int>& controls,
              Interpolation interp);
void set_keys_on_all(const Rig& rig, Clip& clip, const RigPose& pose, float frame, Interpolation interp);
// One channel (0..5: translate X..rotate Z) of one control.
void set_channel_key(const Rig& rig, Clip& clip, const RigPose& pose, float frame, int control, int channel,
                     Interpolation interp);
// One custom attribute (an index into rig.attributes).
void set_attribute_key(const Rig& rig, Clip& clip, const RigPose& pose, float frame, int attribute, Interpolation interp);

// Removes every key on `frame` of the named controls (every control when empty); returns how
// many keys went.
int delete_keys(Clip& clip, float frame, const std::vector<std::string>& controls = {});
// Moves the keys on `from` to `to` (replacing keys already there); returns how many moved.
int move_keys(Clip& clip, float from, float to, const std::vector<std::string>& controls = {});

// The keys of some controls on one frame, for pasting on another frame or side.
struct CopiedControl {
    std::array<std::optional<AnimKey>, kChannelCount> channels;
    std::map<std::string, AnimKey> attributes;
};
struct CopiedKeys {
    std::map<std::string, CopiedControl> controls;
    bool empty() const { return controls.empty(); }
};
CopiedKeys copy_keys(const Clip& clip, float frame, const std::vector<std::string>& controls = {});
// Keys the copied values on `frame`. Mirrored: the copied controls' values as a pose, mirrored
// (mirror_pose), keyed on each control's partner (the same channels; centre controls mirror
// onto themselves). Controls the rig lacks are skipped.
void paste_keys(const Rig& rig, Clip& clip, const CopiedKeys& keys, float frame, bool mirrored);

}  // namespace rs
