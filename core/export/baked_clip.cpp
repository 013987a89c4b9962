// glTF's sampling of a kept channel (see baked_clip.h).
#include "core/export/baked_clip.h"

#include <algorithm>

namespace rs {

const char* gltf_interpolation(KeptInterpolation interp) {
    switch (interp) {
        case KeptInterpolation::Step: return "STEP";
        case KeptInterpolation::Linear: return "LINEAR";
        case KeptInterpolation::CubicSpline: return "CUBICSPLINE";
    }
    return "LINEAR";
}

namespace {

glm::dvec4 normalised(const glm::dvec4& v, bool rotation) { return rotation ? glm::normalize(v) : v; }

}  // namespace

glm::dvec4 sample_kept(const KeptChannel& c, float t, bool rotation) {
    const bool cubic = c.interp == KeptInterpolation::CubicSpline;
    const auto value = [&](size_t k) { return c.values[cubic ? 3 * k + 1 : k]; };
    if (t <= c.times.front()) return value(0);
    if (t >= c.times.back()) return value(c.times.size() - 1);
    const size_t k = size_t(std::upper_bound(c.times.begin(), c.times.end(), t) - c.times.begin()) - 1;
    const double td = double(c.times[k + 1]) - double(c.times[k]), s = (double(t) - double(c.times[k])) / td;
    switch (c.interp) {
        case KeptInterpolation::Step: return value(k);
        case KeptInterpolation::Linear: {
            if (!rotation) return glm::mix(value(k), value(k + 1), s);
            const glm::dvec4 a = value(k), b = value(k + 1);
            const glm::dquat q = glm::slerp(glm::dquat(a.w, a.x, a.y, a.z), glm::dquat(b.w, b.x, b.y, b.z), s);
            return {q.x, q.y, q.z, q.w};
        }
        case KeptInterpolation::CubicSpline: break;
    }
    // The spec's Hermite: tangents b_k (out of key k) and a_k+1 (into key k + 1) scaled by td.
    const double s2 = s * s, s3 = s2 * s;
    const glm::dvec4 p = (2 * s3 - 3 * s2 + 1) * value(k) + td * (s3 - 2 * s2 + s) * c.values[3 * k + 2] +
                         (-2 * s3 + 3 * s2) * value(k + 1) + td * (s3 - s2) * c.values[3 * (k + 1)];
    return normalised(p, rotation);
}

}  // namespace rs
