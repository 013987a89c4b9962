// One animated channel: keys in time, each with the interpolation that leads to the next key
// (Maya's out tangent). Sampling is a pure function of the keys; smooth segments use clamped
// automatic tangents (a monotone cubic Hermite), so the curve never leaves the range of the
// two keys it joins: flat between equal keys, flat at a local peak or dip, and flat at the
// first and last key.
#pragma once
#include <string>
#include <vector>

namespace rs {

enum class Interpolation { Stepped, Linear, Smooth };
const char* interpolation_name(Interpolation interp);             // "stepped", "linear", "smooth"
bool interpolation_from_name(const std::string& name, Interpolation& out);  // false when unknown

struct AnimKey {
    float frame = 0.0f;
    float value = 0.0f;
    Interpolation interp = Interpolation::Smooth;  // from this key to the next one
};

struct AnimCurve {
    std::vector<AnimKey> keys;  // sorted by frame, no two on the same frame

    bool empty() const { return keys.empty(); }
    // Sets (or replaces) the key on `frame`, keeping the keys sorted.
    void set_key(float frame, float value, Interpolation interp);
    // Removes the key on `frame` (within 1e-4 of a frame); false when there is none.
    bool remove_key(float frame);
    const AnimKey* key_at(float frame) const;  // nullptr when no key there
};

// The curve's value at `frame` (any real frame): the first key's value before it, the last
// key's after it. Empty curves give `fallback`.
float sample_curve(const AnimCurve& curve, float frame, float fallback = 0.0f);

// The clamped automatic slope (value per frame) at key i: 0 at the ends and wherever the two
// neighbouring segments do not rise or fall the same way; else the Catmull-Rom slope, limited
// to 3 times the smaller neighbouring secant slope (Fritsch-Carlson: then each smooth segment
// is monotone, so it cannot overshoot).
float auto_tangent(const AnimCurve& curve, size_t i);

// Rotation channels in degrees: each key is moved by whole turns to within 180 degrees of the
// key before it, so interpolation takes the short way (-170 then 170 becomes -170 then -190,
// through 180 rather than through 0). The same rotations, other numbers.
void unwrap_angles(AnimCurve& curve);

}  // namespace rs
