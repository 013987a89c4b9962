#include "core/geom/ray.h"

#include <algorithm>
#include <cmath>

namespace rs {

std::optional<TriangleHit> ray_triangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float min_det) {
    const glm::vec3 e1 = b - a, e2 = c - a;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (std::fabs(det) < min_det) return std::nullopt;  // ray parallel to the triangle
    const float inv = 1.0f / det;
    const glm::vec3 s = ray.origin - a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return std::nullopt;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return std::nullopt;
    const float t = glm::dot(e2, q) * inv;
    if (!(t > 0.0f)) return std::nullopt;
    return TriangleHit{t, u, v};
}

std::vector<float> ray_hits(const Mesh& mesh, const Ray& ray) {
    std::vector<float> hits;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const auto hit = ray_triangle(ray, mesh.positions[mesh.indices[t]], mesh.positions[mesh.indices[t + 1]],
                                      mesh.positions[mesh.indices[t + 2]], 1e-12f);
        if (hit) hits.push_back(hit->t);
    }
    std::sort(hits.begin(), hits.end());
    return hits;
}

std::optional<glm::vec3> middle_under_ray(const Mesh& mesh, const Ray& ray) {
    std::vector<float> hits = ray_hits(mesh, ray);
    // A ray through a shared edge or vertex hits two triangles at the same distance: merge them.
    hits.erase(std::unique(hits.begin(), hits.end(), [](float x, float y) { return std::fabs(x - y) < 1e-6f * std::max(1.0f, x); }),
               hits.end());
    if (hits.size() < 2) return std::nullopt;
    return ray.origin + ray.direction * (0.5f * (hits[0] + hits[1]));
}

}  // namespace rs
