// Driven keys: monotone cubic Hermite (Fritsch-Carlson) with a lead/follow bias (see
// driven_curve.h for the formulas).
#include "core/rig/driven_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rs {
namespace {

// Copies the keys into the curve, sorted by x; rejects bad key sets.
void set_keys(DrivenCurve& c, std::span<const DrivenKey> keys) {
    if (keys.size() > size_t(kDrivenCurveMaxKeys))
        throw std::invalid_argument("driven curve: more than 4 keys");
    for (const DrivenKey& key : keys)
        if (!std::isfinite(key.x) || !std::isfinite(key.y))
            throw std::invalid_argument("driven curve: a key is not a finite number");
    DrivenKey k[kDrivenCurveMaxKeys];
    std::copy(keys.begin(), keys.end(), k);
    c.count = int(keys.size());
    std::sort(k, k + c.count, [](const DrivenKey& a, const DrivenKey& b) { return a.x < b.x; });
    for (int i = 0; i < c.count; ++i) {
        if (i > 0 && !(k[i].x > k[i - 1].x))
            throw std::invalid_argument("driven curve: two keys share the driver value");
        c.x[i] = k[i].x;
        c.y[i] = k[i].y;
    }
}

// Fritsch-Carlson initial slopes: one-sided at the ends, the secants' mean inside (0 at extrema).
void initial_slopes(DrivenCurve& c, const float* d) {
    const int n = c.count;
    c.slope[0] = d[0];
    c.slope[n - 1] = d[n - 2];
    for (int k = 1; k < n - 1; ++k) c.slope[k] = d[k - 1] * d[k] > 0.0f ? 0.5f * (d[k - 1] + d[k]) : 0.0f;
}

// The bias: slope factor 1 + b at the rest (x = 0), 1 - b at the outermost key of each side.
void apply_bias(DrivenCurve& c, float b) {
    const float r_pos = std::max(c.x[c.count - 1], 0.0f), r_neg = std::max(-c.x[0], 0.0f);
    for (int k = 0; k < c.count; ++k) {
        const float r = c.x[k] > 0.0f ? r_pos : r_neg;
        const float reach = r > 0.0f ? std::abs(c.x[k]) / r : 0.0f;  // 0 at rest .. 1 outermost
        c.slope[k] *= 1.0f + b * (1.0f - 2.0f * reach);
    }
}

// Fritsch-Carlson step 3: keeps each interval's Hermite monotone (alpha^2 + beta^2 <= 9).
void limit_slopes(DrivenCurve& c, const float* d) {
    for (int k = 0; k + 1 < c.count; ++k) {
        if (d[k] == 0.0f) {
            c.slope[k] = c.slope[k + 1] = 0.0f;
            continue;
        }
        const float a = c.slope[k] / d[k], bb = c.slope[k + 1] / d[k];
        const float r2 = a * a + bb * bb;
        if (r2 > 9.0f) {
            const float tau = 3.0f / std::sqrt(r2);
            c.slope[k] = tau * a * d[k];
            c.slope[k + 1] = tau * bb * d[k];
        }
    }
}

}  // namespace

DrivenCurve make_driven_curve(std::span<const DrivenKey> keys, float bias) {
    DrivenCurve c;
    set_keys(c, keys);
    if (c.count < 2) return c;
    float d[kDrivenCurveMaxKeys - 1];
    for (int k = 0; k + 1 < c.count; ++k) d[k] = (c.y[k + 1] - c.y[k]) / (c.x[k + 1] - c.x[k]);
    initial_slopes(c, d);
    apply_bias(c, std::clamp(std::isfinite(bias) ? bias : 0.0f, -1.0f, 1.0f));
    limit_slopes(c, d);
    return c;
}

float evaluate(const DrivenCurve& c, float x) {
    if (c.count <= 0) return 0.0f;
    if (!(x > c.x[0])) return c.y[0];
    const int last = c.count - 1;
    if (x >= c.x[last]) return c.y[last];
    int k = 0;
    while (x >= c.x[k + 1]) ++k;  // terminates: x < x[last]
    // In double: the float result is then rounded from a monotone value, so stays monotone.
    const double h = double(c.x[k + 1]) - c.x[k];
    const double u = (x - double(c.x[k])) / h, u2 = u * u, u3 = u2 * u;
    const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u;
    const double h01 = -2.0 * u3 + 3.0 * u2, h11 = u3 - u2;
    const float y = float(h00 * c.y[k] + h10 * h * c.slope[k] + h01 * c.y[k + 1] + h11 * h * c.slope[k + 1]);
    // Exact arithmetic stays within the interval's key values; rounding must not step out.
    return std::clamp(y, std::min(c.y[k], c.y[k + 1]), std::max(c.y[k], c.y[k + 1]));
}

}  // namespace rs
