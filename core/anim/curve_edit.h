// One curve's keys edited and drawn by the curve view (ui/curve_view_panel.cpp): a key moved in
// value and time, and the curve sampled over a frame span for drawing (with sample_curve, the
// same evaluation as playback) with the value range that frames it.
#pragma once
#include "core/anim/anim_curve.h"

#include <string>
#include <vector>

namespace rs {

// Moves the key on `old_frame` to `new_frame` with `value`, keeping its interpolation. Refused
// (false, the curve untouched, `why` says it) when there is no key on old_frame, a number is
// not finite, new_frame is outside [first, last], or another key is on new_frame.
bool move_curve_key(AnimCurve& curve, float old_frame, float new_frame, float value, float first, float last,
                    std::string* why = nullptr);

// `count` values at frames spread evenly from f0 to f1 (both included; count >= 2): value i
// is sample_curve at f0 + (f1 - f0) * (i / (count - 1)).
std::vector<float> sample_curve_span(const AnimCurve& curve, float f0, float f1, int count, float fallback = 0.0f);

struct ValueRange {
    float lo = 0.0f, hi = 0.0f;
};
// The lowest and highest values from f0 to f1 (the keys there and `count` samples between):
// what a view shows to frame the curve. An empty curve gives {fallback, fallback}.
ValueRange curve_value_range(const AnimCurve& curve, float f0, float f1, int count, float fallback = 0.0f);

}  // namespace rs
