// The surface a weight brush works on: the welded vertices of core/mesh/topology (one per
// distinct position, so a UV seam never splits a stroke), each with its neighbours along the
// surface and the original vertices it stands for. Built once per mesh; a dab then costs a
// pass over the welded positions and a few operations per vertex under the brush.
#pragma once
#include "core/mesh/mesh.h"

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace rs {

struct PaintSurface {
    std::vector<glm::vec3> positions;      // per welded vertex, rest positions
    std::vector<int> neighbour_start;      // CSR: welded vertex w's neighbours are
    std::vector<int> neighbours;           //   neighbours[neighbour_start[w] .. neighbour_start[w + 1])
    std::vector<int> original_start;       // CSR: the original vertices of welded vertex w are
    std::vector<int> originals;            //   originals[original_start[w] .. original_start[w + 1])
    std::vector<int> welded_of;            // original vertex -> welded vertex
    std::vector<int> mirror;               // welded vertex -> its mirror image (x -> -x), or -1
    float diagonal = 0.0f;                 // of the rest bounds

    size_t size() const { return positions.size(); }
    std::span<const int> neighbours_of(int w) const {
        return {neighbours.data() + neighbour_start[size_t(w)], size_t(neighbour_start[size_t(w) + 1] - neighbour_start[size_t(w)])};
    }
    std::span<const int> originals_of(int w) const {
        return {originals.data() + original_start[size_t(w)], size_t(original_start[size_t(w) + 1] - original_start[size_t(w)])};
    }
    int representative(int w) const { return originals[size_t(original_start[size_t(w)])]; }
};

// Mirror images are found within 1e-4 of the diagonal, as the automatic weights' symmetry does.
PaintSurface make_paint_surface(const Mesh& mesh);

}  // namespace rs
