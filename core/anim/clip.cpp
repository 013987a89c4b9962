// Clips: channel names, keyed frames and the project's JSON form (see clip.h).
#include "core/anim/clip.h"

#include "core/base/input_error.h"

#include <algorithm>
#include <cmath>

namespace rs {
namespace {

constexpr const char* kChannelNames[kChannelCount] = {"translateX", "translateY", "translateZ",
                                                      "rotateX",    "rotateY",    "rotateZ"};

json curve_json(const AnimCurve& curve) {
    json keys = json::array();
    for (const AnimKey& k : curve.keys) keys.push_back({float_json(k.frame), float_json(k.value), interpolation_name(k.interp)});
    return keys;
}

AnimCurve curve_from_json(const json& j, const JsonPlace& place) {
    if (!j.is_array()) place.fail("keys must be an array of [frame, value, interpolation]");
    AnimCurve curve;
    for (size_t i = 0; i < j.size(); ++i) {
        const JsonPlace at = place.at("key " + std::to_string(i));
        const json& k = j[i];
        if (!k.is_array() || k.size() != 3) at.fail("must be [frame, value, interpolation]");
        const float frame = json_as_float(k[0], at), value = json_as_float(k[1], at);
        Interpolation interp;
        if (!interpolation_from_name(json_as_string(k[2], at), interp))
            at.fail("interpolation must be \"stepped\", \"linear\" or \"smooth\"");
        if (!curve.keys.empty() && !(frame > curve.keys.back().frame)) at.fail("keys must be in increasing frames");
        curve.keys.push_back({frame, value, interp});
    }
    return curve;
}

}  // namespace

const char* channel_name(int channel) { return channel >= 0 && channel < kChannelCount ? kChannelNames[channel] : ""; }

int channel_from_name(const std::string& name) {
    for (int c = 0; c < kChannelCount; ++c)
        if (name == kChannelNames[c]) return c;
    return -1;
}

bool ControlAnim::empty() const {
    for (const AnimCurve& c : channels)
        if (!c.empty()) return false;
    for (const auto& [name, c] : attributes)
        if (!c.empty()) return false;
    return true;
}

bool valid_fps(int fps) { return fps == 24 || fps == 30 || fps == 60; }

std::vector<float> keyed_frames(const Clip& clip, const std::vector<std::string>& controls) {
    std::vector<float> frames;
    auto add = [&frames](const AnimCurve& c) {
        for (const AnimKey& k : c.keys) frames.push_back(k.frame);
    };
    for (const auto& [name, anim] : clip.controls) {
        if (!controls.empty() && std::find(controls.begin(), controls.end(), name) == controls.end()) continue;
        for (const AnimCurve& c : anim.channels) add(c);
        for (const auto& [attr, c] : anim.attributes) add(c);
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end(), [](float a, float b) { return std::abs(a - b) <= 1e-4f; }),
                 frames.end());
    return frames;
}

json clip_json(const Clip& clip) {
    json controls = json::object();
    for (const auto& [name, anim] : clip.controls) {
        json entry = json::object();
        for (int c = 0; c < kChannelCount; ++c)
            if (!anim.channels[c].empty()) entry[kChannelNames[c]] = curve_json(anim.channels[c]);
        json attrs = json::object();
        for (const auto& [attr, curve] : anim.attributes)
            if (!curve.empty()) attrs[attr] = curve_json(curve);
        if (!attrs.empty()) entry["attributes"] = attrs;
        if (!entry.empty()) controls[name] = entry;
    }
    return json{{"name", clip.name}, {"fps", clip.fps}, {"range", {clip.start, clip.end}}, {"controls", controls}};
}

Clip clip_from_json(const json& j, const std::string& file, const std::string& where) {
    const JsonPlace place{file, where};
    json_object(j, place);
    Clip clip;
    clip.name = json_string(j, "name", place);
    if (clip.name.empty()) place.fail("\"name\" must not be empty");
    clip.fps = json_int_or(j, "fps", 24, 1, 1000, place);
    if (!valid_fps(clip.fps)) place.fail("\"fps\" must be 24, 30 or 60");
    const json& range = json_array_member(j, "range", place);
    if (range.size() != 2) place.fail("\"range\" must be [start, end]");
    clip.start = json_as_int(range[0], -100000, 100000, place.at("range"));
    clip.end = json_as_int(range[1], -100000, 100000, place.at("range"));
    if (clip.end < clip.start) place.fail("\"range\" ends before it starts");
    const json& controls = json_object(json_member(j, "controls", place), place.at("controls"));
    for (const auto& [name, entry] : controls.items()) {
        const JsonPlace cp = place.at("control '" + name + "'");
        json_object(entry, cp);
        ControlAnim& anim = clip.controls[name];
        for (const auto& [key, value] : entry.items()) {
            if (key == "attributes") {
                for (const auto& [attr, keys] : json_object(value, cp.at("attributes")).items())
                    anim.attributes[attr] = curve_from_json(keys, cp.at(attr));
                continue;
            }
            const int c = channel_from_name(key);
            if (c < 0) cp.fail("unknown channel '" + key + "'");
            anim.channels[c] = curve_from_json(value, cp.at(key));
        }
    }
    return clip;
}

}  // namespace rs
