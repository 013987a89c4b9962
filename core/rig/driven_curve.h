// Driven keys (Maya's set driven key, paper 9.6): a custom attribute such as a finger's curl,
// in degrees (-180..180, zero at rest), drives a joint rotation in degrees through a few keys,
// e.g. curl -30 -> -15, 0 -> 0, 90 -> 90 (crunch below zero, curl above).
//
// Between keys: a monotone cubic Hermite spline (Fritsch-Carlson), so it never overshoots a
// key's value and is monotone wherever the keys are; `bias` bends it so the joints of a finger
// can lead or follow each other (the base joint leads with bias > 0, the tip follows with
// bias < 0). Outside the keys the value is CLAMPED to the first / last key (no extrapolation).
//
// Built once (make_driven_curve, may throw), evaluated every frame (evaluate: no allocation,
// a handful of flops).
#pragma once
#include <span>

namespace rs {

constexpr int kDrivenCurveMaxKeys = 4;

struct DrivenKey {
    float x = 0.0f;  // driver attribute value, degrees
    float y = 0.0f;  // driven rotation, degrees
};

// A built curve: keys sorted by strictly increasing x, with their Hermite slopes dy/dx.
struct DrivenCurve {
    float x[kDrivenCurveMaxKeys] = {};
    float y[kDrivenCurveMaxKeys] = {};
    float slope[kDrivenCurveMaxKeys] = {};
    int count = 0;  // 0: evaluates to 0; 1: a constant
};

// Keys in any order (sorted here), 0..4 of them, finite, with distinct x; throws
// std::invalid_argument otherwise.
// Slopes (Fritsch & Carlson 1980): with secants d_k = (y_{k+1} - y_k) / (x_{k+1} - x_k),
//   m_0 = d_0, m_last = d_last, interior m_k = (d_{k-1} + d_k) / 2, or 0 where the secants
//   change sign or one is 0 (a local extremum stays flat: no overshoot);
// then bias b in [-1, 1] (clamped) scales each slope by
//   f(x_k) = 1 + b (1 - 2 |x_k| / R),  R = the keys' extent on x_k's side of zero,
// i.e. 1 + b at the rest key (x = 0) and 1 - b at the outermost keys: with b > 0 the value
// moves fast just away from rest and eases into the extremes (it leads); with two keys
// (0, 0), (X, Y) the middle value is Y (1/2 + b/4).
// Last, the monotonicity limit: per interval, if a = m_k / d_k and c = m_{k+1} / d_k have
// a^2 + c^2 > 9, both are scaled by 3 / sqrt(a^2 + c^2).
DrivenCurve make_driven_curve(std::span<const DrivenKey> keys, float bias = 0.0f);

// The driven value at driver value x: y of the first/last key outside [x_first, x_last],
// else the cubic Hermite on the key interval holding x:
//   u = (x - x_k) / h, h = x_{k+1} - x_k,
//   y = h00(u) y_k + h10(u) h m_k + h01(u) y_{k+1} + h11(u) h m_{k+1},
//   h00 = 2u^3 - 3u^2 + 1, h10 = u^3 - 2u^2 + u, h01 = -2u^3 + 3u^2, h11 = u^3 - u^2.
// NaN x reads as the first key.
float evaluate(const DrivenCurve& curve, float x);

}  // namespace rs
