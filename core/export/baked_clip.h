// An animation clip as an export carries it: baked at the clip's fps into one local translation
// and rotation per exported joint per frame (the deform skeleton of export_skeleton.h), so any
// engine plays what the control rig did (IK feet, foot roll, spline spine) without the rig.
// Where a joint follows one control's keys exactly (keep_keys.h), its translation or rotation
// can instead be kept as those keys: a glTF STEP, LINEAR or CUBICSPLINE sampler at the key times.
#pragma once
#include "core/export/export_skeleton.h"

#include <string>
#include <vector>

namespace rs {

enum class KeptInterpolation { Step, Linear, CubicSpline };
const char* gltf_interpolation(KeptInterpolation interp);  // "STEP", "LINEAR", "CUBICSPLINE"

// One joint's translation or rotation as keys, read by glTF's sampler rules.
struct KeptChannel {
    KeptInterpolation interp = KeptInterpolation::Linear;
    std::vector<float> times;        // seconds from the clip's first frame, increasing, the first 0
    std::vector<glm::dvec4> values;  // per time: x y z (translation) or x y z w (rotation);
                                     // CUBICSPLINE: in-tangent, value, out-tangent per time, the
                                     // tangents in units per second (glTF scales them by the interval)
    bool empty() const { return times.empty(); }
};

// The value glTF gives at time t (clamped to the first and last key): STEP holds, LINEAR lerps
// (slerps a rotation), CUBICSPLINE is the Hermite cubic with tangents times the interval (and a
// rotation normalised).
glm::dvec4 sample_kept(const KeptChannel& channel, float t, bool rotation);

struct BakedClip {
    std::string name;
    int fps = 24;
    std::vector<LocalPose> frames;  // frame k at time k / fps seconds, one transform per exported joint
    // Per exported joint, or empty: the channels kept as keys (the others are the frames').
    std::vector<KeptChannel> translation_keys, rotation_keys;
};

}  // namespace rs
