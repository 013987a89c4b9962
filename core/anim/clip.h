// An animation clip by names, as the project stores it: per control, one curve per channel
// (translate X, Y, Z, rotate X, Y, Z in the control's own channels, zero at rest) and one per
// custom attribute. Names, not indices, so the keys outlive rebuilds of the rig (as NamedPose).
// Frames are the clip's own numbers (frame 1 is the first frame of a range 1..24); seconds are
// (frame - start) / fps.
#pragma once
#include "core/anim/anim_curve.h"
#include "core/base/json_util.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace rs {

// The six control channels in one order: translate X, Y, Z, then rotate X, Y, Z.
constexpr int kChannelCount = 6;
const char* channel_name(int channel);           // "translateX" ... "rotateZ"
int channel_from_name(const std::string& name);  // -1 when unknown
inline bool is_rotate_channel(int channel) { return channel >= 3; }

struct ControlAnim {
    std::array<AnimCurve, kChannelCount> channels;
    std::map<std::string, AnimCurve> attributes;
    bool empty() const;
};

struct Clip {
    std::string name = "clip";
    int fps = 24;                // 24, 30 or 60
    int start = 1, end = 24;     // the range, frames included
    std::map<std::string, ControlAnim> controls;

    int frame_count() const { return end - start + 1; }
    float seconds(float frame) const { return (frame - float(start)) / float(fps); }
};

bool valid_fps(int fps);  // 24, 30 or 60

// Every frame that holds a key on one of the named controls (all controls when `controls` is
// empty), sorted, each once.
std::vector<float> keyed_frames(const Clip& clip, const std::vector<std::string>& controls = {});

// {"name", "fps", "range": [start, end], "controls": {"NAME": {"translateX": [[frame, value,
// "smooth"], ...], ..., "attributes": {"footRoll": [...]}}}}: only channels with keys.
json clip_json(const Clip& clip);
Clip clip_from_json(const json& j, const std::string& file, const std::string& where);  // InputError on bad shape

}  // namespace rs
