// Where the brush is: the surface point under the cursor on the mesh as shown (posed, or at
// rest), carried back to rest space through the triangle's barycentric coordinates, where the
// brush measures its distances.
#pragma once
#include "core/geom/ray.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace rs {

struct SurfaceHit {
    int triangle = -1;
    float u = 0.0f, v = 0.0f;  // barycentrics of corners 1 and 2 (corner 0 has 1 - u - v)
    float t = 0.0f;            // along the ray
    glm::vec3 point{0.0f};     // on the shown surface
    glm::vec3 normal{0.0f};    // the shown triangle's unit normal, facing the ray's origin
};

// The nearest triangle the ray crosses (Moller-Trumbore, both faces), on `shown` positions.
std::optional<SurfaceHit> pick_surface(std::span<const glm::vec3> shown, std::span<const uint32_t> indices, const Ray& ray);

// The hit's point on other positions of the same vertices (the rest mesh).
glm::vec3 point_on(const SurfaceHit& hit, std::span<const glm::vec3> positions, std::span<const uint32_t> indices);

// The hit triangle's corner nearest the hit point (the largest barycentric).
uint32_t nearest_corner(const SurfaceHit& hit, std::span<const uint32_t> indices);

}  // namespace rs
