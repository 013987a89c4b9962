// Sampling a clip into the rig's pose at a frame. The clip is bound to the rig once (names
// resolved to control and attribute indices, curves the rig cannot use skipped), so sampling a
// frame is a pass over flat arrays with no look-up by name: a bake of 600 frames or playback
// does not search strings.
#pragma once
#include "core/anim/clip.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

struct BoundCurve {
    const AnimCurve* curve = nullptr;
    int control = -1;    // a control channel: pose.channels[control], channel 0..5
    int channel = -1;
    int attribute = -1;  // or an attribute (channel -1)
    bool stepped = false;   // toggles and choices hold their value until the next key
    float min = 0.0f, max = 0.0f;  // the attribute's range (sampled values are clamped)
};

struct BoundClip {
    std::vector<BoundCurve> curves;
    std::vector<std::string> unknown;  // "NAME" or "NAME.attribute" the rig does not have
};

// The clip's curves on this rig. The clip must outlive the result (it points at its curves).
BoundClip bind_clip(const Rig& rig, const Clip& clip);

// Writes the keyed channels and attributes at `frame` into `pose`; the others keep their values
// (the caller chooses rest or the current pose under the animation).
void sample_bound_clip(const BoundClip& bound, float frame, RigPose& pose);

// bind_clip then sample_bound_clip over `base`.
RigPose sample_clip(const Rig& rig, const Clip& clip, float frame, const RigPose& base);

}  // namespace rs
