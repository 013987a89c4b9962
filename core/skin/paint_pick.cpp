#include "core/skin/paint_pick.h"

namespace rs {

std::optional<SurfaceHit> pick_surface(std::span<const glm::vec3> shown, std::span<const uint32_t> indices, const Ray& ray) {
    std::optional<SurfaceHit> best;
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        if (indices[t] >= shown.size() || indices[t + 1] >= shown.size() || indices[t + 2] >= shown.size()) continue;
        const glm::vec3 a = shown[indices[t]], b = shown[indices[t + 1]], c = shown[indices[t + 2]];
        const auto hit = ray_triangle(ray, a, b, c, 1e-20f);
        if (!hit || (best && hit->t >= best->t)) continue;
        glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        if (glm::dot(n, ray.direction) > 0.0f) n = -n;
        best = SurfaceHit{int(t / 3), hit->u, hit->v, hit->t, ray.origin + hit->t * ray.direction, n};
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
