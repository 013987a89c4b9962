// Is a point inside the character's body? Point-in-mesh by ray crossings, six rays voting, with
// the triangles binned once per mesh so a query costs a few microseconds (guide checks run on
// every widget drag).
//
// The six rays run both ways along the three axes of a fixed frame tilted off the world axes
// (so no ray runs along the mirror plane or a grid line of a generated mesh). For each axis the
// triangles are projected onto the plane across it and binned in a 2D grid: a ray along +axis
// or -axis from a point meets only the triangles of the one cell the point projects into.
// A ray says "inside" when it crosses the surface an odd number of times, or when its signed
// crossings (the winding number) are non-zero, so parts that overlap (eyes in a head) and
// inward-facing closed parts still count. On a closed surface all six agree; on an open one
// (a hole at a neck or sleeve) the rays that escape through the hole are outvoted.
#pragma once
#include "core/mesh/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rs {

struct InsideVotes {
    int inside = 0;  // rays that say inside
    int rays = 0;    // rays asked: 6, or 0 for an empty mesh
};

class InsideMesh {
public:
    InsideMesh() = default;  // no surface: nothing is inside
    explicit InsideMesh(const Mesh& mesh);  // copies what it needs; `mesh` may go away

    InsideVotes votes(const glm::vec3& p) const;
    bool inside(const glm::vec3& p) const;  // a strict majority of the rays (4 of 6)

    // Distance from p to the nearest triangle, or max_distance when none is closer.
    float surface_distance(const glm::vec3& p, float max_distance) const;

    // Not inside, and farther than `tolerance` from the surface: a point on the skin is not out.
    // False for an empty mesh (there is nothing to be outside of).
    bool outside_by_more_than(const glm::vec3& p, float tolerance) const;

    bool empty() const { return indices_.empty(); }
    static std::array<glm::vec3, 3> ray_axes();  // the three axes, orthonormal and right-handed
    size_t triangle_count() const { return indices_.size() / 3; }

private:
    // Triangles projected along `w` and binned by their (u, v) bounding boxes (CSR lists).
    struct ProjectedGrid {
        glm::vec3 u{1, 0, 0}, v{0, 1, 0}, w{0, 0, 1};  // right-handed: u x v = w
        std::vector<glm::vec3> frame_positions;      // every vertex as (u, v, w) coordinates
        glm::vec2 lo{0.0f}, hi{0.0f};
        float inv_cell = 1.0f;
        int nu = 0, nv = 0;
        std::vector<uint32_t> cell_start;  // nu * nv + 1 offsets into cell_tris
        std::vector<uint32_t> cell_tris;   // triangle numbers
    };
    // Triangles binned by their 3D bounding boxes, for the distance query.
    struct SurfaceGrid {
        glm::vec3 lo{0.0f};
        float cell = 1.0f;
        glm::ivec3 n{0};
        std::vector<uint32_t> cell_start, cell_tris;
    };

    void build_projected(ProjectedGrid& g) const;
    void build_surface();
    // Crossings of the rays from p along +w (first) and -w (second): does each say inside?
    std::array<bool, 2> ray_pair(const ProjectedGrid& g, const glm::vec3& p) const;

    std::vector<glm::vec3> positions_;
    std::vector<uint32_t> indices_;  // valid, non-degenerate-index triangles only
    std::array<ProjectedGrid, 3> grids_;
    SurfaceGrid surface_;
};

}  // namespace rs
