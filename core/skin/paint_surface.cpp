#include "core/skin/paint_surface.h"

#include "core/mesh/topology.h"
#include "core/skin/mirror_weights.h"

#include <algorithm>

namespace rs {

namespace {
constexpr float kMirrorTolerance = 1e-4f;  // of the diagonal, as core/skin/heat_weights.cpp
}

PaintSurface make_paint_surface(const Mesh& mesh) {
    const Topology topo = build_topology(mesh);
    PaintSurface s;
    const size_t n = topo.mesh.n_vertices();
    s.positions.resize(n);
    s.neighbour_start.assign(n + 1, 0);
    for (const auto vh : topo.mesh.vertices()) {
        const auto p = topo.mesh.point(vh);
        s.positions[size_t(vh.idx())] = glm::vec3(p[0], p[1], p[2]);
        for (const auto nb : topo.mesh.vv_range(vh)) s.neighbours.push_back(nb.idx());
        s.neighbour_start[size_t(vh.idx()) + 1] = int(s.neighbours.size());
    }
    s.welded_of = topo.welded_of;
    s.original_start.assign(n + 1, 0);
    for (int w : s.welded_of) ++s.original_start[size_t(w) + 1];
    for (size_t w = 0; w < n; ++w) s.original_start[w + 1] += s.original_start[w];
    s.originals.resize(s.welded_of.size());
    std::vector<int> fill(s.original_start.begin(), s.original_start.end() - 1);
    for (size_t v = 0; v < s.welded_of.size(); ++v) s.originals[size_t(fill[size_t(s.welded_of[v])]++)] = int(v);
    const Bounds b = compute_bounds(mesh);
    s.diagonal = glm::length(b.max - b.min);
    s.mirror = mirror_points(s.positions, kMirrorTolerance * s.diagonal);
    return s;
}

}  // namespace rs
