// Point-in-mesh by voting rays over binned triangles.
//
// A ray along +w from q crosses triangle abc when q's projection (q.u, q.v) lies in the
// projected triangle, i.e. the three edge orientations
//     E(a, b, q) = (b.u - a.u)(q.v - a.v) - (b.v - a.v)(q.u - a.u)
// have one sign, and the surface there is ahead: its depth, interpolated with the barycentric
// weights (E(b,c,q), E(c,a,q), E(a,b,q)) / sum, is >= q.w. The common sign is the triangle's
// facing: +1 when its normal points along +w, i.e. the ray leaves the body there.
//
// A point exactly on a projected edge or vertex must be counted by exactly one triangle of a
// closed surface, or the parity breaks (generated meshes put vertices on grid lines, and
// points on the mirror plane meet them). Two things make that so: E is evaluated with the
// edge's endpoints in a fixed (lexicographic) order, so neighbours across an edge get exactly
// opposite values; and E = 0 is broken as if q were moved by (eps, eps^2), whose sign is that
// of -(b.v - a.v), or of (b.u - a.u) when that is zero ("simulation of simplicity").
#include "core/geom/inside_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs {

namespace {

struct Orientation {
    int sign;  // never 0 unless a == b
    double e;  // E(a, b, q), exact sign, value used for the barycentric weights
};

Orientation orient(glm::vec2 a, glm::vec2 b, glm::vec2 q) {
    const bool swap = b.x < a.x || (b.x == a.x && b.y < a.y);
    if (swap) std::swap(a, b);
    const double e = (double(b.x) - a.x) * (double(q.y) - a.y) - (double(b.y) - a.y) * (double(q.x) - a.x);
    int s = e > 0.0 ? 1 : (e < 0.0 ? -1 : 0);
    if (s == 0) s = b.y < a.y ? 1 : (b.y > a.y ? -1 : (b.x > a.x ? 1 : (b.x < a.x ? -1 : 0)));
    return swap ? Orientation{-s, -e} : Orientation{s, e};
}

// Closest point to p on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
glm::vec3 closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return a;
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = va + vb + vc;
    if (!(std::fabs(denom) > 0.0f)) return a;  // degenerate triangle: a vertex is close enough
    return a + ab * (vb / denom) + ac * (vc / denom);
}

// Cell of coordinate x on an axis starting at lo with n cells, clamped (NaN gives 0) before
// the conversion so far-off points cannot overflow it.
int cell_of(float x, float lo, float inv_cell, int n) {
    const float c = std::floor((x - lo) * inv_cell);
    return c >= 0.0f && c < static_cast<float>(n) ? static_cast<int>(c) : (c >= static_cast<float>(n) ? n - 1 : 0);
}

// Fills CSR lists from per-triangle cell ranges: for_each_cell(t, f) calls f(cell) for each.
template <class ForEachCell>
void fill_cells(size_t cells, size_t tris, std::vector<uint32_t>& start, std::vector<uint32_t>& out, ForEachCell for_each_cell) {
    start.assign(cells + 1, 0);
    for (size_t t = 0; t < tris; ++t) for_each_cell(t, [&](size_t c) { ++start[c + 1]; });
    for (size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    out.resize(start[cells]);
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t t = 0; t < tris; ++t) for_each_cell(t, [&](size_t c) { out[fill[c]++] = static_cast<uint32_t>(t); });
}

}  // namespace

// A fixed rotation well away from the world axes.
std::array<glm::vec3, 3> InsideMesh::ray_axes() {
    const glm::vec3 a = glm::normalize(glm::vec3(0.91f, 0.29f, 0.19f));
    const glm::vec3 t(-0.23f, 0.95f, 0.31f);
    const glm::vec3 b = glm::normalize(t - glm::dot(t, a) * a);
    return {a, b, glm::cross(a, b)};
}

InsideMesh::InsideMesh(const Mesh& mesh) : positions_(mesh.positions) {
    const size_t n = positions_.size();
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (a >= n || b >= n || c >= n || a == b || b == c || a == c) continue;
        indices_.insert(indices_.end(), {a, b, c});
    }
    if (indices_.empty()) return;
    const std::array<glm::vec3, 3> axes = ray_axes();
    for (int k = 0; k < 3; ++k) {
        grids_[k].w = axes[k];
        grids_[k].u = axes[(k + 1) % 3];
        grids_[k].v = axes[(k + 2) % 3];
        build_projected(grids_[k]);
    }
    build_surface();
}

// About sqrt(T)/2 square cells along the longer side: a dozen or two triangles per
// occupied cell on a character.
void InsideMesh::build_projected(ProjectedGrid& g) const {
    g.frame_positions.resize(positions_.size());
    g.lo = glm::vec2(std::numeric_limits<float>::max());
    g.hi = -g.lo;
    for (size_t i = 0; i < positions_.size(); ++i) {
        const glm::vec3& p = positions_[i];
        g.frame_positions[i] = glm::vec3(glm::dot(g.u, p), glm::dot(g.v, p), glm::dot(g.w, p));
    }
    for (uint32_t i : indices_) {
        g.lo = glm::min(g.lo, glm::vec2(g.frame_positions[i]));
        g.hi = glm::max(g.hi, glm::vec2(g.frame_positions[i]));
    }
    const int res = std::clamp(static_cast<int>(std::sqrt(double(triangle_count())) / 2.0), 1, 256);
    const float extent = std::max(g.hi.x - g.lo.x, g.hi.y - g.lo.y);
    g.inv_cell = extent > 0.0f ? res / extent : 0.0f;
    g.nu = std::max(1, static_cast<int>(std::ceil((g.hi.x - g.lo.x) * g.inv_cell)));
    g.nv = std::max(1, static_cast<int>(std::ceil((g.hi.y - g.lo.y) * g.inv_cell)));
    fill_cells(size_t(g.nu) * g.nv, triangle_count(), g.cell_start, g.cell_tris, [&](size_t t, auto&& add) {
        glm::vec2 lo(std::numeric_limits<float>::max()), hi = -lo;
        for (int j = 0; j < 3; ++j) {
            lo = glm::min(lo, glm::vec2(g.frame_positions[indices_[3 * t + j]]));
            hi = glm::max(hi, glm::vec2(g.frame_positions[indices_[3 * t + j]]));
        }
        const int u0 = cell_of(lo.x, g.lo.x, g.inv_cell, g.nu), u1 = cell_of(hi.x, g.lo.x, g.inv_cell, g.nu);
        const int v0 = cell_of(lo.y, g.lo.y, g.inv_cell, g.nv), v1 = cell_of(hi.y, g.lo.y, g.inv_cell, g.nv);
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) add(size_t(v) * g.nu + u);
    });
}

// About 1.5 cbrt(T) cubic cells along the longest side (50 for the 37k-triangle samples: cells
// of 3.6 cm on a 1.8 m biped, so a 1.8 cm query touches at most 8 cells).
void InsideMesh::build_surface() {
    SurfaceGrid& s = surface_;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi = -lo;
    for (uint32_t i : indices_) {
        lo = glm::min(lo, positions_[i]);
        hi = glm::max(hi, positions_[i]);
    }
    const int res = std::clamp(static_cast<int>(1.5 * std::cbrt(double(triangle_count()))), 1, 96);
    const glm::vec3 size = hi - lo;
    const float extent = std::max({size.x, size.y, size.z});
    s.lo = lo;
    s.cell = extent > 0.0f ? extent / res : 1.0f;
    s.n = glm::max(glm::ivec3(1), glm::ivec3(glm::ceil(size / s.cell)));
    const float inv = 1.0f / s.cell;
    fill_cells(size_t(s.n.x) * s.n.y * s.n.z, triangle_count(), s.cell_start, s.cell_tris, [&](size_t t, auto&& add) {
        glm::vec3 tlo = positions_[indices_[3 * t]], thi = tlo;
        for (int j = 1; j < 3; ++j) {
            tlo = glm::min(tlo, positions_[indices_[3 * t + j]]);
            thi = glm::max(thi, positions_[indices_[3 * t + j]]);
        }
        glm::ivec3 c0, c1;
        for (int a = 0; a < 3; ++a) {
            c0[a] = cell_of(tlo[a], s.lo[a], inv, s.n[a]);
            c1[a] = cell_of(thi[a], s.lo[a], inv, s.n[a]);
        }
        for (int z = c0.z; z <= c1.z; ++z)
            for (int y = c0.y; y <= c1.y; ++y)
                for (int x = c0.x; x <= c1.x; ++x) add((size_t(z) * s.n.y + y) * s.n.x + x);
    });
}

std::array<bool, 2> InsideMesh::ray_pair(const ProjectedGrid& g, const glm::vec3& p) const {
    const glm::vec3 q(glm::dot(g.u, p), glm::dot(g.v, p), glm::dot(g.w, p));
    if (!(q.x >= g.lo.x && q.x <= g.hi.x && q.y >= g.lo.y && q.y <= g.hi.y)) return {false, false};  // or NaN
    const size_t cell = size_t(cell_of(q.y, g.lo.y, g.inv_cell, g.nv)) * g.nu + cell_of(q.x, g.lo.x, g.inv_cell, g.nu);
    int crossings[2] = {0, 0}, winding[2] = {0, 0};  // [0] ahead (+w), [1] behind (-w)
    const glm::vec2 q2(q);
    for (uint32_t k = g.cell_start[cell]; k < g.cell_start[cell + 1]; ++k) {
        const uint32_t* tri = &indices_[3 * size_t(g.cell_tris[k])];
        const glm::vec3 &a = g.frame_positions[tri[0]], &b = g.frame_positions[tri[1]], &c = g.frame_positions[tri[2]];
        const glm::vec2 a2(a), b2(b), c2(c);
        const Orientation ab = orient(a2, b2, q2), bc = orient(b2, c2, q2), ca = orient(c2, a2, q2);
        if (ab.sign == 0 || ab.sign != bc.sign || bc.sign != ca.sign) continue;
        const double sum = ab.e + bc.e + ca.e;  // twice the projected area, signed
        if (sum == 0.0) continue;                // seen edge-on: no area to cross
        const double depth = (bc.e * a.z + ca.e * b.z + ab.e * c.z) / sum;
        const int side = depth >= q.z ? 0 : 1;
        ++crossings[side];
        winding[side] += side == 0 ? ab.sign : -ab.sign;  // +1 where the ray leaves the body
    }
    return {crossings[0] % 2 == 1 || winding[0] != 0, crossings[1] % 2 == 1 || winding[1] != 0};
}

InsideVotes InsideMesh::votes(const glm::vec3& p) const {
    InsideVotes v;
    if (empty()) return v;
    for (const ProjectedGrid& g : grids_) {
        for (bool in : ray_pair(g, p)) v.inside += in ? 1 : 0;
        v.rays += 2;
    }
    return v;
}

bool InsideMesh::inside(const glm::vec3& p) const {
    const InsideVotes v = votes(p);
    return 2 * v.inside > v.rays;
}

float InsideMesh::surface_distance(const glm::vec3& p, float max_distance) const {
    const SurfaceGrid& s = surface_;
    if (empty() || !(max_distance > 0.0f)) return std::max(max_distance, 0.0f);
    const glm::vec3 hi = s.lo + glm::vec3(s.n) * s.cell;
    if (glm::any(glm::lessThan(p + max_distance, s.lo)) || glm::any(glm::greaterThan(p - max_distance, hi)))
        return max_distance;
    const float inv = 1.0f / s.cell;
    glm::ivec3 c0, c1;
    for (int a = 0; a < 3; ++a) {
        c0[a] = cell_of(p[a] - max_distance, s.lo[a], inv, s.n[a]);
        c1[a] = cell_of(p[a] + max_distance, s.lo[a], inv, s.n[a]);
    }
    float best2 = max_distance * max_distance;  // a triangle in several cells is just tested again
    for (int z = c0.z; z <= c1.z; ++z)
        for (int y = c0.y; y <= c1.y; ++y)
            for (int x = c0.x; x <= c1.x; ++x) {
                const size_t cell = (size_t(z) * s.n.y + y) * s.n.x + x;
                for (uint32_t k = s.cell_start[cell]; k < s.cell_start[cell + 1]; ++k) {
                    const uint32_t* tri = &indices_[3 * size_t(s.cell_tris[k])];
                    const glm::vec3 d = p - closest_on_triangle(p, positions_[tri[0]], positions_[tri[1]], positions_[tri[2]]);
                    best2 = std::min(best2, glm::dot(d, d));
                }
            }
    return std::sqrt(best2);
}

bool InsideMesh::outside_by_more_than(const glm::vec3& p, float tolerance) const {
    if (empty() || inside(p)) return false;
    return surface_distance(p, tolerance) >= tolerance;
}

}  // namespace rs
