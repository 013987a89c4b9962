// Keys, their sampling and the clamped automatic tangents (see anim_curve.h).
#include "core/anim/anim_curve.h"

#include <algorithm>
#include <cmath>

namespace rs {
namespace {

constexpr float kSameFrame = 1e-4f;

}  // namespace

const char* interpolation_name(Interpolation interp) {
    switch (interp) {
        case Interpolation::Stepped: return "stepped";
        case Interpolation::Linear: return "linear";
        case Interpolation::Smooth: return "smooth";
    }
    return "smooth";
}

bool interpolation_from_name(const std::string& name, Interpolation& out) {
    for (Interpolation i : {Interpolation::Stepped, Interpolation::Linear, Interpolation::Smooth})
        if (name == interpolation_name(i)) {
            out = i;
            return true;
        }
    return false;
}

void AnimCurve::set_key(float frame, float value, Interpolation interp) {
    auto it = std::lower_bound(keys.begin(), keys.end(), frame - kSameFrame,
                               [](const AnimKey& k, float f) { return k.frame < f; });
    if (it != keys.end() && std::abs(it->frame - frame) <= kSameFrame) {
        *it = {frame, value, interp};
        return;
    }
    keys.insert(it, {frame, value, interp});
}

bool AnimCurve::remove_key(float frame) {
    for (auto it = keys.begin(); it != keys.end(); ++it)
        if (std::abs(it->frame - frame) <= kSameFrame) {
            keys.erase(it);
            return true;
        }
    return false;
}

const AnimKey* AnimCurve::key_at(float frame) const {
    for (const AnimKey& k : keys)
        if (std::abs(k.frame - frame) <= kSameFrame) return &k;
    return nullptr;
}

float auto_tangent(const AnimCurve& curve, size_t i) {
    const std::vector<AnimKey>& k = curve.keys;
    if (i == 0 || i + 1 >= k.size()) return 0.0f;
    const float d0 = (k[i].value - k[i - 1].value) / (k[i].frame - k[i - 1].frame);
    const float d1 = (k[i + 1].value - k[i].value) / (k[i + 1].frame - k[i].frame);
    if (!(d0 * d1 > 0.0f)) return 0.0f;  // a peak, a dip or a flat side: flat
    const float m = (k[i + 1].value - k[i - 1].value) / (k[i + 1].frame - k[i - 1].frame);
    const float limit = 3.0f * std::min(std::abs(d0), std::abs(d1));
    return std::clamp(m, -limit, limit);
}

float sample_curve(const AnimCurve& curve, float frame, float fallback) {
    const std::vector<AnimKey>& k = curve.keys;
    if (k.empty() || !std::isfinite(frame)) return k.empty() ? fallback : k.front().value;
    if (frame <= k.front().frame) return k.front().value;
    if (frame >= k.back().frame) return k.back().value;
    // The segment [i, i + 1] holding the frame.
    const size_t i = size_t(std::upper_bound(k.begin(), k.end(), frame,
                                             [](float f, const AnimKey& key) { return f < key.frame; }) -
                            k.begin()) -
                     1;
    const AnimKey &a = k[i], &b = k[i + 1];
    const float h = b.frame - a.frame;
    const float s = (frame - a.frame) / h;
    switch (a.interp) {
        case Interpolation::Stepped: return a.value;
        case Interpolation::Linear: return a.value + (b.value - a.value) * s;
        case Interpolation::Smooth: break;
    }
    // Cubic Hermite with the automatic slopes m0, m1 (per frame, so scaled by h).
    const float m0 = auto_tangent(curve, i) * h, m1 = auto_tangent(curve, i + 1) * h;
    const float s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * a.value + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * b.value + (s3 - s2) * m1;
}

void unwrap_angles(AnimCurve& curve) {
    for (size_t i = 1; i < curve.keys.size(); ++i) {
        const float prev = curve.keys[i - 1].value;
        float& v = curve.keys[i].value;
        v -= 360.0f * std::round((v - prev) / 360.0f);
    }
}

}  // namespace rs
