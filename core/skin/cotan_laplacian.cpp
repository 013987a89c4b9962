#include "core/skin/cotan_laplacian.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rs {

namespace {

// The tufted cover as a halfedge mesh. Side s (a triangle of the cover) owns halfedges 3s,
// 3s + 1, 3s + 2, in order around it. Sides [0, F) are the input triangles (a, b, c), sides
// [F, 2F) their backs (a, c, b). Edges carry the (intrinsic) lengths.
struct Cover {
    std::vector<uint32_t> tail;       // per halfedge: the vertex it leaves
    std::vector<uint32_t> twin;       // per halfedge: the glued halfedge (opposite direction)
    std::vector<uint32_t> edge;       // per halfedge: its edge
    std::vector<uint32_t> edge_half;  // per edge: one of its two halfedges
    std::vector<double> length;       // per edge
    std::vector<double> cot;          // per halfedge: cot of the angle opposite it in its side
};

uint32_t next(uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
uint32_t prev(uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

// Area from edge lengths (Heron, in the cancellation-safe product form), >= 0.
double triangle_area(double a, double b, double c) {
    const double s = (a + b + c) * (-a + b + c) * (a - b + c) * (a + b - c);
    return s > 0.0 ? 0.25 * std::sqrt(s) : 0.0;
}

// The cot of the angle opposite each halfedge of side s (halfedges s, s + 1, s + 2), kept in
// c.cot: (b^2 + c^2 - a^2) / (4 area) for the halfedge of length a, one area for the side.
void update_cotangents(Cover& c, uint32_t s) {
    const double l[3] = {c.length[c.edge[s]], c.length[c.edge[s + 1]], c.length[c.edge[s + 2]]};
    const double squares = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    const double area4 = 4.0 * std::max(triangle_area(l[0], l[1], l[2]), 1e-30 * squares);
    for (int k = 0; k < 3; ++k) c.cot[s + k] = (squares - 2.0 * l[k] * l[k]) / area4;
}

// Sharp and Crane's mollification: the shift delta >= 0 that gives every triangle a margin
// l_a + l_b - l_c >= eps on each corner, eps = 1e-6 * mean edge length.
double mollify_delta(std::span<const double> front_lengths) {
    if (front_lengths.empty()) return 0.0;
    const double mean = std::accumulate(front_lengths.begin(), front_lengths.end(), 0.0) / double(front_lengths.size());
    const double eps = 1e-6 * mean;
    double delta = 0.0;
    for (size_t f = 0; f + 2 < front_lengths.size(); f += 3)
        for (int k = 0; k < 3; ++k) {
            const double margin = front_lengths[f + k] + front_lengths[f + (k + 1) % 3] - front_lengths[f + (k + 2) % 3];
            delta = std::max(delta, eps - margin);
        }
    return delta;
}

// Glues the k triangles around one edge u -> v (u < v). up[i] is triangle i's halfedge
// u -> v (on whichever of its sides runs that way), down[i] its halfedge v -> u, third[i]
// its third vertex. The triangles are sorted by angle about the edge; in the wedge between
// consecutive triangles i and i + 1 the side of i facing the wedge (the one holding u -> v,
// whose normal (v - u) x (w - u) points to increasing angle) is glued to the side of i + 1
// facing back (the one holding v -> u).
void glue_edge(Cover& c, std::span<const glm::vec3> p, uint32_t u, uint32_t v, std::vector<uint32_t>& up,
               std::vector<uint32_t>& down, const std::vector<uint32_t>& third) {
    const size_t k = up.size();
    if (k >= 3) {
        const glm::dvec3 pu(p[u]), e = glm::normalize(glm::dvec3(p[v]) - pu);
        auto radial = [&](uint32_t w) {
            const glm::dvec3 d = glm::dvec3(p[w]) - pu;
            return d - glm::dot(d, e) * e;
        };
        glm::dvec3 r0 = radial(third[0]);
        r0 = glm::length(r0) > 0.0 ? glm::normalize(r0) : glm::dvec3(0.0);
        const glm::dvec3 r1 = glm::cross(e, r0);
        std::vector<std::pair<double, size_t>> order(k);
        for (size_t i = 0; i < k; ++i) {
            const glm::dvec3 r = radial(third[i]);
            order[i] = {std::atan2(glm::dot(r, r1), glm::dot(r, r0)), i};
        }
        std::sort(order.begin(), order.end());
        std::vector<uint32_t> su(k), sd(k);
        for (size_t i = 0; i < k; ++i) su[i] = up[order[i].second], sd[i] = down[order[i].second];
        up.swap(su), down.swap(sd);
    }
    for (size_t i = 0; i < k; ++i) {
        const uint32_t a = up[i], b = down[(i + 1) % k];
        c.twin[a] = b, c.twin[b] = a;
    }
}

// Builds the cover with mollified lengths. Front halfedge k of triangle f runs corner k ->
// corner k + 1; its reverse is back halfedge 2 - k of the same triangle.
Cover tufted_cover(std::span<const glm::vec3> p, std::span<const uint32_t> tris, CotanLaplacian& out) {
    const size_t F = tris.size() / 3;
    Cover c;
    c.tail.resize(6 * F), c.twin.resize(6 * F), c.edge.resize(6 * F);
    for (size_t f = 0; f < F; ++f) {
        const uint32_t a = tris[3 * f], b = tris[3 * f + 1], d = tris[3 * f + 2];
        const uint32_t front[3] = {a, b, d}, back[3] = {a, d, b};
        for (int k = 0; k < 3; ++k) c.tail[3 * f + k] = front[k], c.tail[3 * (F + f) + k] = back[k];
    }
    auto head = [&](uint32_t h) { return c.tail[next(h)]; };
    // Group the front halfedges by undirected edge: sorted by (lower vertex, higher vertex,
    // halfedge), bucketed by the lower vertex (a counting sort), then sorted within buckets.
    std::vector<uint32_t> bucket(p.size() + 1, 0);
    for (uint32_t h = 0; h < 3 * F; ++h) ++bucket[std::min(c.tail[h], head(h)) + 1];
    std::partial_sum(bucket.begin(), bucket.end(), bucket.begin());
    std::vector<std::pair<uint64_t, uint32_t>> keyed(3 * F);
    {
        std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1);
        for (uint32_t h = 0; h < 3 * F; ++h) {
            const uint64_t lo = std::min(c.tail[h], head(h)), hi = std::max(c.tail[h], head(h));
            keyed[fill[lo]++] = {(lo << 32) | hi, h};
        }
    }
    for (size_t v = 0; v + 1 < bucket.size(); ++v) std::sort(keyed.begin() + bucket[v], keyed.begin() + bucket[v + 1]);
    std::vector<double> front_len(3 * F);
    for (uint32_t h = 0; h < 3 * F; ++h) front_len[h] = glm::length(glm::dvec3(p[c.tail[h]]) - glm::dvec3(p[head(h)]));
    out.mollify_delta = mollify_delta(front_len);
    std::vector<uint32_t> up, down, third;
    for (size_t g = 0; g < keyed.size();) {
        size_t end = g;
        while (end < keyed.size() && keyed[end].first == keyed[g].first) ++end;
        const uint32_t u = uint32_t(keyed[g].first >> 32), v = uint32_t(keyed[g].first & 0xffffffffu);
        up.clear(), down.clear(), third.clear();
        const uint32_t e = uint32_t(c.length.size());
        for (size_t i = g; i < end; ++i) {
            const uint32_t h = keyed[i].second, f = h / 3, back = 3 * uint32_t(F + f) + (2 - h % 3);
            const bool forward = c.tail[h] == u;
            up.push_back(forward ? h : back), down.push_back(forward ? back : h);
            third.push_back(c.tail[prev(h)]);
        }
        // Each of the k pairings below is one edge of the cover.
        glue_edge(c, p, u, v, up, down, third);
        for (size_t i = 0; i < up.size(); ++i) {
            const uint32_t id = e + uint32_t(i);
            c.edge[up[i]] = c.edge[c.twin[up[i]]] = id;
            c.edge_half.push_back(up[i]);
            c.length.push_back(front_len[keyed[g].second] + out.mollify_delta);
        }
        out.boundary_edges += (end - g == 1);
        out.nonmanifold_edges += (end - g >= 3);
        g = end;
    }
    return c;
}

// Flips edge e (intrinsically) when its two sides differ and its opposite corners are
// distinct vertices. Halfedge h = i -> j in side (i, j, k), its twin j -> i in side (j, i, l);
// afterwards the sides are (l, k, i) and (k, l, j) and the new edge k - l has the length of
// the diagonal of the two triangles laid out flat.
bool flip(Cover& c, uint32_t e) {
    const uint32_t h = c.edge_half[e], t = c.twin[h];
    const uint32_t s0 = h / 3 * 3, s1 = t / 3 * 3;
    if (s0 == s1) return false;
    const uint32_t h1 = next(h), h2 = prev(h), t1 = next(t), t2 = prev(t);
    const uint32_t k = c.tail[h2], l = c.tail[t2];
    if (k == l) return false;
    const double lij = c.length[e], ljk = c.length[c.edge[h1]], lki = c.length[c.edge[h2]];
    const double lil = c.length[c.edge[t1]], llj = c.length[c.edge[t2]];
    const double kx = (lij * lij + lki * lki - ljk * ljk) / (2.0 * lij), ky = std::sqrt(std::max(0.0, lki * lki - kx * kx));
    const double lx = (lij * lij + lil * lil - llj * llj) / (2.0 * lij), ly = -std::sqrt(std::max(0.0, lil * lil - lx * lx));
    const double new_length = std::hypot(kx - lx, ky - ly);
    // Outer halfedges move: h2 -> s0 + 1, t1 -> s0 + 2, t2 -> s1 + 1, h1 -> s1 + 2.
    const uint32_t moved[4] = {h2, t1, t2, h1}, to[4] = {s0 + 1, s0 + 2, s1 + 1, s1 + 2};
    uint32_t tails[4], twins[4], edges[4];
    for (int m = 0; m < 4; ++m) tails[m] = c.tail[moved[m]], twins[m] = c.twin[moved[m]], edges[m] = c.edge[moved[m]];
    auto remap = [&](uint32_t x) {
        for (int m = 0; m < 4; ++m)
            if (moved[m] == x) return to[m];
        return x;
    };
    c.tail[s0] = l, c.tail[s1] = k;
    c.twin[s0] = s1, c.twin[s1] = s0;
    c.edge[s0] = c.edge[s1] = e;
    c.edge_half[e] = s0;
    c.length[e] = new_length;
    for (int m = 0; m < 4; ++m) {
        const uint32_t n = to[m], tw = remap(twins[m]);
        c.tail[n] = tails[m], c.edge[n] = edges[m];
        c.twin[n] = tw, c.twin[tw] = n;
        c.edge_half[edges[m]] = n;
    }
    update_cotangents(c, s0), update_cotangents(c, s1);
    return true;
}

bool is_delaunay(const Cover& c, uint32_t e) {
    const uint32_t h = c.edge_half[e];
    return c.cot[h] + c.cot[c.twin[h]] >= -1e-10;
}

// Flips non-Delaunay edges until none is left (a stack of suspect edges, re-checked after
// each flip's four neighbours changed). Intrinsic Delaunay flipping terminates (Bobenko and
// Springborn 2007); the cap only guards against round-off cycling.
size_t flip_to_delaunay(Cover& c) {
    const size_t edges = c.length.size();
    std::vector<uint32_t> stack(edges);
    std::iota(stack.begin(), stack.end(), 0u);
    std::vector<char> queued(edges, 1);
    size_t flips = 0;
    const size_t cap = 20 * edges + 100;
    while (!stack.empty() && flips < cap) {
        const uint32_t e = stack.back();
        stack.pop_back();
        queued[e] = 0;
        if (is_delaunay(c, e) || !flip(c, e)) continue;
        ++flips;
        const uint32_t s0 = c.edge_half[e] / 3 * 3, s1 = c.twin[c.edge_half[e]] / 3 * 3;
        for (uint32_t n : {s0 + 1, s0 + 2, s1 + 1, s1 + 2})
            if (!queued[c.edge[n]]) queued[c.edge[n]] = 1, stack.push_back(c.edge[n]);
    }
    return flips;
}

}  // namespace

CotanLaplacian cotan_laplacian(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles) {
    CotanLaplacian out;
    const size_t n = positions.size();
    Cover c = tufted_cover(positions, triangles, out);
    c.cot.resize(c.tail.size());
    for (uint32_t side = 0; side < c.tail.size(); side += 3) update_cotangents(c, side);
    out.flips = flip_to_delaunay(c);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(3 * c.length.size() + n);
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(Eigen::Index(n));
    for (uint32_t e = 0; e < c.length.size(); ++e) {
        const uint32_t h = c.edge_half[e];
        const uint32_t i = c.tail[h], j = c.tail[c.twin[h]];
        // (cot alpha + cot beta) / 2 on the cover, halved for the double covering; an edge
        // left non-Delaunay (it could not be flipped) is clamped so the M-matrix holds.
        const double w = std::max(0.0, 0.25 * (c.cot[h] + c.cot[c.twin[h]]));
        if (i == j || w == 0.0) continue;
        entries.emplace_back(i, j, w), entries.emplace_back(j, i, w);
        diagonal[i] -= w, diagonal[j] -= w;
    }
    for (size_t v = 0; v < n; ++v) entries.emplace_back(Eigen::Index(v), Eigen::Index(v), diagonal[Eigen::Index(v)]);
    out.L.resize(Eigen::Index(n), Eigen::Index(n));
    out.L.setFromTriplets(entries.begin(), entries.end());
    out.mass = Eigen::VectorXd::Zero(Eigen::Index(n));
    for (uint32_t s = 0; s < c.tail.size(); s += 3) {
        const double area = triangle_area(c.length[c.edge[s]], c.length[c.edge[s + 1]], c.length[c.edge[s + 2]]);
        for (int k = 0; k < 3; ++k) out.mass[c.tail[s + k]] += area / 6.0;
    }
    return out;
}

}  // namespace rs
