// A bounding volume hierarchy over triangles, for visibility: "does the segment from a vertex
// to a point on a bone cross the surface?" (bone heat, core/skin/heat_weights.cpp), asked some
// hundred thousand times per bind, from several threads at once (queries are const).
//
// Build: top-down, each node split at the best of 12 surface-area-heuristic (SAH) bins along the
// longest axis of its triangles' centroids, leaves of at most 4 triangles. Nodes and triangles
// are stored flat in depth-first order (a node's left child follows it), so a query walks
// contiguous memory. A triangle is kept as its first corner and two edge vectors, which is
// what the Moller-Trumbore test needs.
#pragma once
#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rs {

class TriangleBvh {
public:
    TriangleBvh() = default;  // empty: nothing is ever hit

    // positions: any number of points; indices: 3 per triangle, into positions. Triangles of
    // zero area are kept (they are never hit). `positions` may go away after construction.
    TriangleBvh(std::span<const glm::vec3> positions, std::span<const uint32_t> indices);

    // True when the open segment a -> b crosses a triangle strictly between the parameters
    // t_min and t_max (0 at a, 1 at b). Triangles using the vertex `skip_vertex` (an index
    // into the construction's positions; -1 for none) are ignored: a ray leaving a surface
    // vertex never counts the triangles it starts on.
    bool segment_blocked(const glm::vec3& a, const glm::vec3& b, float t_min, float t_max, int skip_vertex = -1) const;

    // The smallest parameter t in (t_min, t_max) at which the segment crosses a triangle, or
    // t_max when it crosses none (same rules as segment_blocked).
    float first_hit(const glm::vec3& a, const glm::vec3& b, float t_min, float t_max, int skip_vertex = -1) const;

    size_t triangle_count() const { return tris_.size(); }
    size_t node_count() const { return nodes_.size(); }

private:
    struct Node {
        glm::vec3 lo, hi;     // bounds
        uint32_t start = 0;   // leaf: first triangle; inner: index of the right child
        uint32_t count = 0;   // triangles in a leaf, 0 for an inner node (left child = this + 1)
    };
    struct Tri {
        glm::vec3 p0, e1, e2;      // corner and edges p1 - p0, p2 - p0
        uint32_t v[3];             // the construction's vertex indices, for skip_vertex
    };
    struct BuildItem {
        glm::vec3 lo, hi, centroid;
        uint32_t tri;
    };

    template <class Visit>
    void traverse(const glm::vec3& a, const glm::vec3& b, float t_min, float& t_max, int skip_vertex, Visit visit) const;
    uint32_t build(std::vector<BuildItem>& items, uint32_t begin, uint32_t end, int depth);
    uint32_t sah_split(std::vector<BuildItem>& items, uint32_t begin, uint32_t end, const glm::vec3& clo, const glm::vec3& chi,
                       int depth) const;

    std::vector<Node> nodes_;
    std::vector<Tri> tris_;  // in leaf order
};

}  // namespace rs
