// Rays against the mesh: for picking and for snapping a widget into the middle of a limb.
#pragma once
#include "core/mesh/mesh.h"

#include <optional>
#include <vector>

namespace rs {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

// Where the ray crosses triangle (a, b, c), either face (Moller-Trumbore): t > 0 along the
// ray, u and v the barycentric weights of b and c. nullopt when it misses, or when it runs
// parallel to the triangle (|det| below min_det).
struct TriangleHit {
    float t = 0.0f, u = 0.0f, v = 0.0f;
};
std::optional<TriangleHit> ray_triangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float min_det);

// Distances t > 0 along the ray of every triangle it crosses, sorted ascending
// (Moller-Trumbore, both faces counted).
std::vector<float> ray_hits(const Mesh& mesh, const Ray& ray);

// The point halfway between where the ray enters the mesh and where it leaves it again (the
// first two surface hits): the middle of the limb under the cursor. nullopt when the ray
// misses, or when it touches the surface only once (an open mesh seen edge-on).
std::optional<glm::vec3> middle_under_ray(const Mesh& mesh, const Ray& ray);

}  // namespace rs
