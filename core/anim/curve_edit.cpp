// Editing and sampling one curve (see curve_edit.h).
#include "core/anim/curve_edit.h"

#include <algorithm>
#include <cmath>

namespace rs {

bool move_curve_key(AnimCurve& curve, float old_frame, float new_frame, float value, float first, float last,
                    std::string* why) {
    auto refuse = [&](const char* text) {
        if (why) *why = text;
        return false;
    };
    const AnimKey* key = curve.key_at(old_frame);
    if (!key) return refuse("no key on that frame");
    if (!std::isfinite(new_frame) || !std::isfinite(value)) return refuse("the frame and the value must be numbers");
    if (new_frame < first || new_frame > last) return refuse("the frame is outside the clip's range");
    const AnimKey* there = curve.key_at(new_frame);
    if (there && there != key) return refuse("another key is on that frame");
    const Interpolation interp = key->interp;
    curve.remove_key(old_frame);
    curve.set_key(new_frame, value, interp);
    return true;
}

std::vector<float> sample_curve_span(const AnimCurve& curve, float f0, float f1, int count, float fallback) {
    count = std::max(count, 2);
    std::vector<float> out(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        const float t = float(i) / float(count - 1);
        out[size_t(i)] = sample_curve(curve, f0 + (f1 - f0) * t, fallback);
    }
    return out;
}

ValueRange curve_value_range(const AnimCurve& curve, float f0, float f1, int count, float fallback) {
    if (curve.empty()) return {fallback, fallback};
    const std::vector<float> samples = sample_curve_span(curve, f0, f1, count, fallback);
    ValueRange r{samples.front(), samples.front()};
    for (float v : samples) r.lo = std::min(r.lo, v), r.hi = std::max(r.hi, v);
    for (const AnimKey& k : curve.keys)
        if (k.frame >= f0 && k.frame <= f1) r.lo = std::min(r.lo, k.value), r.hi = std::max(r.hi, k.value);
    return r;
}

}  // namespace rs
