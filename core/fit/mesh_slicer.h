// Cross-sections of a mesh by axis-aligned planes, grouped into pieces: a horizontal slice below
// the crotch gives one piece per leg, a slice across the arms one piece per arm and one for
// the torso. The fitting reads limb centres and thicknesses off these pieces.
#pragma once
#include "core/mesh/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rs {

// One connected piece of a cross-section: the closed curve(s) where the surface meets the
// plane, reduced to what the fitting uses.
struct SliceCluster {
    glm::vec3 centre{0.0f};  // length-weighted centroid of the curve: the middle of the limb
    glm::vec3 lo{0.0f}, hi{0.0f};  // bounding box of the curve (the plane's own axis is flat)
    float length = 0.0f;     // total curve length (a circle of radius r: 2 pi r)
    glm::vec3 size() const { return hi - lo; }
};

class MeshSlicer {
public:
    // Keeps the finite, non-degenerate triangles of `mesh`, binned along each axis so that a
    // slice visits only the triangles that can cross its plane.
    explicit MeshSlicer(const Mesh& mesh);

    // The pieces of the cross-section by the plane p[axis] == value. Two segments belong to the
    // same piece when their ends are within `link` (this also joins seams, clothes lying on the
    // skin and pieces of a multi-part mesh); pieces whose boxes overlap in the plane are then
    // merged (an eye inside a head, a sleeve round an arm). Largest (longest curve) first.
    std::vector<SliceCluster> slice(int axis, float value, float link) const;

    const Bounds& bounds() const { return bounds_; }
    float diagonal() const { return glm::length(bounds_.size()); }
    size_t triangle_count() const { return tris_.size(); }
    const std::vector<glm::vec3>& positions() const { return positions_; }  // may include unused ones
    const std::vector<std::array<uint32_t, 3>>& triangles() const { return tris_; }  // the kept ones

private:
    static constexpr int kBins = 128;
    std::vector<glm::vec3> positions_;
    std::vector<std::array<uint32_t, 3>> tris_;
    Bounds bounds_;
    std::array<std::vector<uint32_t>, 3> bin_start_, bin_tris_;  // CSR lists per axis

    int bin_of(int axis, float value) const;
};

}  // namespace rs
