#include "core/sample/sdf.h"

#include <algorithm>
#include <cmath>

namespace rs {

float sdf_sphere(glm::vec3 p, glm::vec3 center, float radius) {
    return glm::length(p - center) - radius;
}

float sdf_ellipsoid(glm::vec3 p, glm::vec3 center, const glm::mat3& axes, glm::vec3 radii) {
    const glm::vec3 q = glm::transpose(axes) * (p - center);  // into the ellipsoid's frame
    // k0 = |q / r| is 1 on the surface; dividing (k0 - 1) by the gradient length |q / r^2| / k0
    // turns that level into an approximate distance.
    const float k0 = glm::length(q / radii);
    const float k1 = glm::length(q / (radii * radii));
    if (k1 == 0.0f) return -std::min(radii.x, std::min(radii.y, radii.z));  // at the centre
    return k0 * (k0 - 1.0f) / k1;
}

float sdf_capsule(glm::vec3 p, glm::vec3 a, glm::vec3 b, float radius) {
    const glm::vec3 pa = p - a, ba = b - a;
    const float len2 = glm::dot(ba, ba);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(pa, ba) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(pa - t * ba) - radius;
}

float sdf_round_cone(glm::vec3 p, glm::vec3 a, glm::vec3 b, float ra, float rb) {
    // Inigo Quilez's exact round cone. In the plane of p and the axis, with y along the axis
    // (scaled by l2) and x the distance from it, the side line touches both circles; the
    // comparisons below pick whether p is closest to the sphere at a, the one at b, or the side.
    const glm::vec3 ba = b - a;
    const float l2 = glm::dot(ba, ba);
    const float rr = ra - rb;
    const float a2 = l2 - rr * rr;
    if (a2 <= 0.0f) return std::min(sdf_sphere(p, a, ra), sdf_sphere(p, b, rb));
    const float il2 = 1.0f / l2;

    const glm::vec3 pa = p - a;
    const float y = glm::dot(pa, ba);
    const float z = y - l2;
    const glm::vec3 xv = pa * l2 - ba * y;
    const float x2 = glm::dot(xv, xv);
    const float y2 = y * y * l2;
    const float z2 = z * z * l2;

    const float k = (rr > 0.0f ? 1.0f : (rr < 0.0f ? -1.0f : 0.0f)) * rr * rr * x2;
    if ((z > 0.0f ? 1.0f : (z < 0.0f ? -1.0f : 0.0f)) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - rb;
    if ((y > 0.0f ? 1.0f : (y < 0.0f ? -1.0f : 0.0f)) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - ra;
    return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - ra;
}

float smooth_min(float a, float b, float k) {
    if (k <= 0.0f) return std::min(a, b);
    // h falls linearly from 1 (a == b) to 0 (|a - b| == k); the parabola h^2 k / 4 joins the two
    // branches of min() with matching slopes, so the blend is C1.
    const float h = std::max(k - std::abs(a - b), 0.0f) / k;
    return std::min(a, b) - h * h * k * 0.25f;
}

float SdfPart::distance(glm::vec3 p) const {
    switch (kind) {
    case Kind::Sphere: return sdf_sphere(p, a, ra);
    case Kind::Ellipsoid: return sdf_ellipsoid(p, a, axes, radii);
    case Kind::Capsule: return sdf_capsule(p, a, b, ra);
    case Kind::RoundCone: return sdf_round_cone(p, a, b, ra, rb);
    }
    return 1e30f;
}

Bounds SdfPart::bounds() const {
    if (kind == Kind::Ellipsoid) {
        // Half extent along world axis i: the length of row i of axes * diag(radii).
        glm::vec3 half(0.0f);
        for (int c = 0; c < 3; ++c) half += glm::abs(axes[c]) * radii[c];
        return {a - half, a + half};
    }
    const glm::vec3 end = kind == Kind::Sphere ? a : b;
    const float r_end = kind == Kind::RoundCone ? rb : ra;
    return {glm::min(a - ra, end - r_end), glm::max(a + ra, end + r_end)};
}

SdfPart sphere_part(glm::vec3 center, float radius, float blend) {
    SdfPart s;
    s.kind = SdfPart::Kind::Sphere;
    s.a = center;
    s.ra = radius;
    s.blend = blend;
    s.bound_center = center;
    s.bound_radius = radius;
    return s;
}

SdfPart ellipsoid_part(glm::vec3 center, glm::vec3 radii, float blend, const glm::mat3& axes) {
    SdfPart s;
    s.kind = SdfPart::Kind::Ellipsoid;
    s.a = center;
    s.radii = radii;
    s.axes = axes;
    s.blend = blend;
    // Outside the ball of the longest semi-axis, k0 >= |q| / r_max and k1 <= k0 / r_min give
    // k0 (k0 - 1) / k1 >= (|q| - r_max) * r_min / r_max.
    const float r_max = std::max(radii.x, std::max(radii.y, radii.z));
    const float r_min = std::min(radii.x, std::min(radii.y, radii.z));
    s.bound_center = center;
    s.bound_radius = r_max;
    s.bound_scale = r_min / r_max;
    return s;
}

SdfPart capsule_part(glm::vec3 a, glm::vec3 b, float radius, float blend) {
    SdfPart s;
    s.kind = SdfPart::Kind::Capsule;
    s.a = a;
    s.b = b;
    s.ra = radius;
    s.rb = radius;
    s.blend = blend;
    s.bound_center = 0.5f * (a + b);
    s.bound_radius = 0.5f * glm::length(b - a) + radius;
    return s;
}

SdfPart round_cone_part(glm::vec3 a, glm::vec3 b, float ra, float rb, float blend) {
    SdfPart s = capsule_part(a, b, ra, blend);
    s.kind = SdfPart::Kind::RoundCone;
    s.rb = rb;
    s.bound_radius = 0.5f * glm::length(b - a) + std::max(ra, rb);
    return s;
}

SdfPart mirror_x(const SdfPart& part) {
    SdfPart m = part;
    m.a.x = -m.a.x;
    m.b.x = -m.b.x;
    m.bound_center.x = -m.bound_center.x;
    // Reflect each axis, then negate the first to keep the frame right-handed; an ellipsoid is
    // symmetric under flipping one of its own axes, so the shape is the exact mirror image.
    for (int c = 0; c < 3; ++c) m.axes[c].x = -m.axes[c].x;
    m.axes[0] = -m.axes[0];
    return m;
}

void SdfShape::add_mirrored_pair(const SdfPart& left) {
    parts.push_back(left);
    parts.push_back(mirror_x(left));
}

float SdfShape::operator()(glm::vec3 p) const {
    if (mirror_symmetric) p.x = std::abs(p.x);
    // A part whose distance is surely at least k beyond the running value changes nothing
    // (smooth_min(d, x, k) == d when x >= d + k), so it is skipped on its bound alone; the
    // margin covers rounding, which keeps the result identical to evaluating every part.
    constexpr float kMargin = 1e-4f;
    float d = 1e30f;
    for (const SdfPart& part : parts) {
        const float bound = part.lower_bound(p);
        if (bound > kMargin && bound > d + part.blend + kMargin) continue;
        d = smooth_min(d, part.distance(p), part.blend);
    }
    return d;
}

Bounds SdfShape::bounds() const {
    if (parts.empty()) return {};
    Bounds box = parts.front().bounds();
    float max_blend = 0.0f;
    for (const SdfPart& part : parts) {
        const Bounds b = part.bounds();
        box.min = glm::min(box.min, b.min);
        box.max = glm::max(box.max, b.max);
        max_blend = std::max(max_blend, part.blend);
    }
    // A smooth union lies within k/4 of the hard union.
    box.min -= glm::vec3(0.25f * max_blend);
    box.max += glm::vec3(0.25f * max_blend);
    if (mirror_symmetric) {
        const float half = std::max(std::abs(box.min.x), std::abs(box.max.x));
        box.min.x = -half;
        box.max.x = half;
    }
    return box;
}

}  // namespace rs
