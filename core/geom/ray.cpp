#include "core/geom/ray.h"

#include <algorithm>
#include <cmath>

namespace rs {

std::vector<float> ray_hits(const Mesh& mesh, const Ray& ray) {
    std::vector<float> hits;
    const float eps = 1e-12f;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3& a = mesh.positions[mesh.indices[t]];
        const glm::vec3 e1 = mesh.positions[mesh.indices[t + 1]] - a;
        const glm::vec3 e2 = mesh.positions[mesh.indices[t + 2]] - a;
        const glm::vec3 p = glm::cross(ray.direction, e2);
        const float det = glm::dot(e1, p);
        if (std::fabs(det) < eps) continue;  // ray parallel to the triangle
        const float inv = 1.0f / det;
        const glm::vec3 s = ray.origin - a;
        const float u = glm::dot(s, p) * inv;
        if (u < 0.0f || u > 1.0f) continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(ray.direction, q) * inv;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float dist = glm::dot(e2, q) * inv;
        if (dist > 0.0f) hits.push_back(dist);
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
