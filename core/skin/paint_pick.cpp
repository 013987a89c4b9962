#include "core/skin/paint_pick.h"

#include <cmath>

namespace rs {

std::optional<SurfaceHit> pick_surface(std::span<const glm::vec3> shown, std::span<const uint32_t> indices, const Ray& ray) {
    std::optional<SurfaceHit> best;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        if (indices[t] >= shown.size() || indices[t + 1] >= shown.size() || indices[t + 2] >= shown.size()) continue;
        const glm::vec3 a = shown[indices[t]], e1 = shown[indices[t + 1]] - a, e2 = shown[indices[t + 2]] - a;
        const glm::vec3 p = glm::cross(ray.direction, e2);
        const float det = glm::dot(e1, p);
        if (std::fabs(det) < 1e-20f) continue;
        const float inv = 1.0f / det;
        const glm::vec3 s = ray.origin - a;
        const float u = glm::dot(s, p) * inv;
        if (u < 0.0f || u > 1.0f) continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(ray.direction, q) * inv;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float dist = glm::dot(e2, q) * inv;
        if (dist <= 0.0f || (best && dist >= best->t)) continue;
        glm::vec3 n = glm::normalize(glm::cross(e1, e2));
        if (glm::dot(n, ray.direction) > 0.0f) n = -n;
        best = SurfaceHit{int(t / 3), u, v, dist, ray.origin + dist * ray.direction, n};
    }
    return best;
}

glm::vec3 point_on(const SurfaceHit& hit, std::span<const glm::vec3> positions, std::span<const uint32_t> indices) {
    const size_t t = size_t(hit.triangle) * 3;
    return (1.0f - hit.u - hit.v) * positions[indices[t]] + hit.u * positions[indices[t + 1]] + hit.v * positions[indices[t + 2]];
}

uint32_t nearest_corner(const SurfaceHit& hit, std::span<const uint32_t> indices) {
    const size_t t = size_t(hit.triangle) * 3;
    const float w0 = 1.0f - hit.u - hit.v;
    if (w0 >= hit.u && w0 >= hit.v) return indices[t];
    return hit.u >= hit.v ? indices[t + 1] : indices[t + 2];
}

}  // namespace rs
