#include "core/sample/marching_tetrahedra.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <tuple>
#include <unordered_map>

namespace rs {
namespace {

constexpr uint32_t kNoPartner = 0xffffffffu;

// A grid node by signed integer coordinates; its position is (i, j, k) * cell.
struct Node {
    int i, j, k;
};

// A cube corner c in 0..7 sits at offset (c & 1, c >> 1 & 1, c >> 2 & 1).
glm::ivec3 corner_offset(int c) { return {c & 1, (c >> 1) & 1, (c >> 2) & 1}; }

using Tet = std::array<int, 4>;  // four cube corners

// The six tetrahedra of the Kuhn (Freudenthal) split around the diagonal from corner 0 to 7: one
// per monotone path 0 -> 0 + e_a -> 0 + e_a + e_b -> 7. Every square face is then cut along its
// diagonal from its lowest to its highest corner, the same from both cubes sharing it. Cubes on
// the x < 0 side use the mirror image (corner bit x flipped): their y-z faces keep the same
// diagonal, so the two halves still agree at x = 0, and the whole split is mirror symmetric.
// Each tetrahedron is listed with positive orientation (det(v1-v0, v2-v0, v3-v0) > 0).
std::array<Tet, 6> kuhn_tets(bool mirrored) {
    static const int axis_orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    std::array<Tet, 6> tets;
    for (int t = 0; t < 6; ++t) {
        const int a = 1 << axis_orders[t][0], b = 1 << axis_orders[t][1];
        Tet tet = {0, a, a | b, 7};
        if (mirrored)
            for (int& c : tet) c ^= 1;
        const glm::ivec3 o = corner_offset(tet[0]);
        const glm::ivec3 e1 = corner_offset(tet[1]) - o, e2 = corner_offset(tet[2]) - o, e3 = corner_offset(tet[3]) - o;
        const int det = (e1.y * e2.z - e1.z * e2.y) * e3.x + (e1.z * e2.x - e1.x * e2.z) * e3.y + (e1.x * e2.y - e1.y * e2.x) * e3.z;
        if (det < 0) std::swap(tet[2], tet[3]);
        tets[t] = tet;
    }
    return tets;
}

// The 12 even permutations of four tetrahedron vertices: relabelling by one keeps orientation.
std::vector<std::array<int, 4>> even_permutations() {
    std::vector<std::array<int, 4>> perms;
    std::array<int, 4> p = {0, 1, 2, 3};
    do {
        int inversions = 0;
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) inversions += p[a] > p[b];
        if (inversions % 2 == 0) perms.push_back(p);
    } while (std::next_permutation(p.begin(), p.end()));
    return perms;
}

class TetMesher {
public:
    TetMesher(const std::function<float(glm::vec3)>& f, Bounds box, float cell, bool mirror_x)
        : f_(f), cell_(cell) {
        lo_ = glm::ivec3(glm::floor(box.min / cell)) - 1;
        hi_ = glm::ivec3(glm::ceil(box.max / cell)) + 1;
        if (mirror_x) {
            hi_.x = std::max(std::abs(lo_.x), std::abs(hi_.x));
            lo_.x = -hi_.x;
        }
        dim_ = hi_ - lo_ + 1;
    }

    Mesh run();
    // Vertex v's mirror image across x = 0: itself on the plane, kNoPartner if f is not
    // symmetric there.
    std::vector<uint32_t> mirror_partners() const;

private:
    size_t node_id(Node n) const {
        return size_t(n.i - lo_.x) + size_t(dim_.x) * (size_t(n.j - lo_.y) + size_t(dim_.y) * size_t(n.k - lo_.z));
    }
    glm::vec3 node_position(Node n) const { return glm::vec3(float(n.i), float(n.j), float(n.k)) * cell_; }
    void sample_field();
    void march_cube(Node base);
    void march_tet(const std::array<Node, 4>& nodes);
    uint32_t edge_vertex(Node a, Node b);
    void emit_quad(uint32_t ac, uint32_t ad, uint32_t bd, uint32_t bc);

    const std::function<float(glm::vec3)>& f_;
    float cell_;
    glm::ivec3 lo_, hi_, dim_;
    std::vector<float> value_;
    std::unordered_map<uint64_t, uint32_t> edge_vertex_;
    std::vector<std::pair<Node, Node>> vertex_edge_;  // the grid edge each vertex lies on
    Mesh mesh_;
    std::array<Tet, 6> tets_[2] = {kuhn_tets(false), kuhn_tets(true)};
    std::vector<std::array<int, 4>> even_perms_ = even_permutations();
};

void TetMesher::sample_field() {
    // Values within eps of 0 are pushed off it so no vertex lands on a grid node (two edges
    // would then share a point); the outer layer is forced outside so the surface closes.
    // NaN counts as outside, and values are clamped so interpolation stays finite.
    const float eps = 1e-3f * cell_, big = 1e3f * cell_;
    value_.resize(size_t(dim_.x) * dim_.y * dim_.z);
    for (int k = lo_.z; k <= hi_.z; ++k)
        for (int j = lo_.y; j <= hi_.y; ++j)
            for (int i = lo_.x; i <= hi_.x; ++i) {
                const Node n{i, j, k};
                float v = f_(node_position(n));
                v = std::isnan(v) ? big : std::clamp(v, -big, big);
                if (std::abs(v) < eps) v = v < 0.0f ? -eps : eps;
                const bool border = i == lo_.x || i == hi_.x || j == lo_.y || j == hi_.y || k == lo_.z || k == hi_.z;
                if (border) v = std::max(v, eps);
                value_[node_id(n)] = v;
            }
}

uint32_t TetMesher::edge_vertex(Node a, Node b) {
    // Interpolate from the endpoint first in (|i|, j, k, i) order, so that an edge and its
    // mirror image compute bit-for-bit mirrored points.
    auto key = [](Node n) { return std::make_tuple(std::abs(n.i), n.j, n.k, n.i); };
    if (key(b) < key(a)) std::swap(a, b);
    const size_t ia = node_id(a), ib = node_id(b);
    const uint64_t edge = uint64_t(std::min(ia, ib)) * value_.size() + std::max(ia, ib);
    const auto [it, inserted] = edge_vertex_.try_emplace(edge, uint32_t(mesh_.positions.size()));
    if (!inserted) return it->second;
    const float fa = value_[ia], fb = value_[ib];
    const float t = fa / (fa - fb);  // signs differ, so 0 < t < 1
    const glm::vec3 pa = node_position(a), pb = node_position(b);
    mesh_.positions.push_back(pa + t * (pb - pa));
    vertex_edge_.push_back({a, b});
    return it->second;
}

void TetMesher::emit_quad(uint32_t ac, uint32_t ad, uint32_t bd, uint32_t bc) {
    // The quad ac-ad-bd-bc lies inside one tetrahedron, so its diagonal is a free choice: take
    // the shorter one (better triangles). Ties go to a mirror-invariant key (a vertex's grid edge
    // with |i|) so the mirror image of a tetrahedron is split the same way.
    const auto& p = mesh_.positions;
    auto len2 = [&](uint32_t u, uint32_t v) { const glm::vec3 d = p[u] - p[v]; return glm::dot(d, d); };
    auto sym_key = [&](uint32_t v) {
        const auto& [a, b] = vertex_edge_[v];
        return std::make_tuple(std::abs(a.i), a.j, a.k, std::abs(b.i), b.j, b.k);
    };
    const float d1 = len2(ac, bd), d2 = len2(ad, bc);
    bool first = d1 < d2;
    if (d1 == d2) first = std::min(sym_key(ac), sym_key(bd)) < std::min(sym_key(ad), sym_key(bc));
    auto& idx = mesh_.indices;
    if (first) idx.insert(idx.end(), {ac, ad, bd, ac, bd, bc});
    else idx.insert(idx.end(), {ac, ad, bc, ad, bd, bc});
}

void TetMesher::march_tet(const std::array<Node, 4>& n) {
    std::array<bool, 4> in;
    int inside = 0;
    for (int v = 0; v < 4; ++v) inside += in[v] = value_[node_id(n[v])] < 0.0f;
    if (inside == 0 || inside == 4) return;
    // Relabel by an even permutation (orientation kept) into one of three canonical cases. For a
    // positive tetrahedron, triangle (v1, v2, v3) faces away from v0; the cut triangle on edges
    // 01, 02, 03 inherits that, so it faces out when v0 alone is inside.
    for (const auto& perm : even_perms_) {
        const Node a = n[perm[0]], b = n[perm[1]], c = n[perm[2]], d = n[perm[3]];
        const bool ia = in[perm[0]], ib = in[perm[1]], ic = in[perm[2]], id = in[perm[3]];
        auto& idx = mesh_.indices;
        if (inside == 1 && ia) {
            idx.insert(idx.end(), {edge_vertex(a, b), edge_vertex(a, c), edge_vertex(a, d)});
            return;
        }
        if (inside == 3 && !ia) {
            idx.insert(idx.end(), {edge_vertex(a, b), edge_vertex(a, d), edge_vertex(a, c)});
            return;
        }
        if (inside == 2 && ia && ib && !ic && !id) {
            // a, b inside, c, d outside: quad ac-ad-bd-bc winds to face c and d.
            const uint32_t ac = edge_vertex(a, c), ad = edge_vertex(a, d);
            const uint32_t bd = edge_vertex(b, d), bc = edge_vertex(b, c);
            emit_quad(ac, ad, bd, bc);
            return;
        }
    }
}

void TetMesher::march_cube(Node base) {
    const auto& tets = tets_[base.i < 0 ? 1 : 0];
    for (const Tet& tet : tets) {
        std::array<Node, 4> nodes;
        for (int v = 0; v < 4; ++v) {
            const glm::ivec3 o = corner_offset(tet[v]);
            nodes[v] = {base.i + o.x, base.j + o.y, base.k + o.z};
        }
        march_tet(nodes);
    }
}

Mesh TetMesher::run() {
    sample_field();
    for (int k = lo_.z; k < hi_.z; ++k)
        for (int j = lo_.y; j < hi_.y; ++j)
            for (int i = lo_.x; i < hi_.x; ++i) march_cube({i, j, k});
    mesh_.primitives.push_back({0, uint32_t(mesh_.indices.size()), -1});
    return mesh_;
}

std::vector<uint32_t> TetMesher::mirror_partners() const {
    std::vector<uint32_t> partner(vertex_edge_.size());
    for (uint32_t v = 0; v < partner.size(); ++v) {
        const auto& [a, b] = vertex_edge_[v];
        const size_t ia = node_id({-a.i, a.j, a.k}), ib = node_id({-b.i, b.j, b.k});
        const auto it = edge_vertex_.find(uint64_t(std::min(ia, ib)) * value_.size() + std::max(ia, ib));
        partner[v] = it != edge_vertex_.end() ? it->second : kNoPartner;
    }
    return partner;
}

// Vertex neighbours from the triangles, as sorted lists in one flat array (CSR).
struct Adjacency {
    std::vector<uint32_t> start, neighbours;
};

Adjacency vertex_adjacency(const Mesh& mesh) {
    std::vector<std::vector<uint32_t>> lists(mesh.positions.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            const uint32_t u = mesh.indices[t + e], v = mesh.indices[t + (e + 1) % 3];
            lists[u].push_back(v);
            lists[v].push_back(u);
        }
    Adjacency adj;
    adj.start.push_back(0);
    for (auto& l : lists) {
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
        adj.neighbours.insert(adj.neighbours.end(), l.begin(), l.end());
        adj.start.push_back(uint32_t(adj.neighbours.size()));
    }
    return adj;
}

// Makes partner vertices exact mirror images (x negated), averaging the two; negation and
// commutative sums are exact, so the result is symmetric to the bit.
void symmetrize(std::vector<glm::vec3>& p, const std::vector<uint32_t>& partner) {
    for (uint32_t v = 0; v < p.size(); ++v) {
        const uint32_t m = partner[v];
        if (m < v || m == kNoPartner) continue;
        if (m == v) {
            p[v].x = 0.0f;
            continue;
        }
        const glm::vec3 a = p[v], b = p[m];
        const glm::vec3 s(0.5f * (a.x - b.x), 0.5f * (a.y + b.y), 0.5f * (a.z + b.z));
        p[v] = s;
        p[m] = glm::vec3(-s.x, s.y, s.z);
    }
}

// Central-difference gradient of f at p, step h.
glm::vec3 gradient(const std::function<float(glm::vec3)>& f, glm::vec3 p, float h) {
    return glm::vec3(f(p + glm::vec3(h, 0, 0)) - f(p - glm::vec3(h, 0, 0)),
                     f(p + glm::vec3(0, h, 0)) - f(p - glm::vec3(0, h, 0)),
                     f(p + glm::vec3(0, 0, h)) - f(p - glm::vec3(0, 0, h))) / (2.0f * h);
}

// Tangential Laplacian relaxation: each vertex moves halfway to its neighbours' mean, minus the
// part of that move along the surface normal, then one Newton step back onto the surface
// (p -= f(p) g / |g|^2, at most a cell). Vertices slide within the surface towards even
// spacing; connectivity never changes. The gradient of the projection serves as the normal of
// the next round, so a round costs seven evaluations of f per vertex.
void relax(Mesh& mesh, const std::function<float(glm::vec3)>& f, float cell, int iterations,
           const std::vector<uint32_t>* partner) {
    if (iterations <= 0) return;
    const Adjacency adj = vertex_adjacency(mesh);
    const float h = 0.05f * cell;
    std::vector<glm::vec3>& p = mesh.positions;
    std::vector<glm::vec3> next(p.size()), normal(p.size());
    for (size_t v = 0; v < p.size(); ++v) normal[v] = sdf_normal(f, p[v], h);
    for (int it = 0; it < iterations; ++it) {
        for (uint32_t v = 0; v < p.size(); ++v) {
            const uint32_t b = adj.start[v], e = adj.start[v + 1];
            glm::vec3 mean(0.0f);
            for (uint32_t n = b; n < e; ++n) mean += p[adj.neighbours[n]];
            mean /= float(std::max(e - b, 1u));
            glm::vec3 move = 0.5f * (mean - p[v]);
            move -= glm::dot(move, normal[v]) * normal[v];
            next[v] = p[v] + move;
        }
        if (partner) symmetrize(next, *partner);
        for (uint32_t v = 0; v < p.size(); ++v) {
            const glm::vec3 g = gradient(f, next[v], h);
            const float g2 = glm::dot(g, g);
            if (!(g2 > 1e-12f)) {
                p[v] = next[v];
                continue;
            }
            glm::vec3 step = -f(next[v]) * g / g2;
            const float len = glm::length(step);
            if (len > cell) step *= cell / len;
            p[v] = next[v] + step;
            normal[v] = g / std::sqrt(g2);
        }
    }
}

}  // namespace

glm::vec3 sdf_normal(const std::function<float(glm::vec3)>& f, glm::vec3 p, float h) {
    const glm::vec3 g = gradient(f, p, h);
    const float len = glm::length(g);
    return len > 0.0f ? g / len : glm::vec3(0.0f, 1.0f, 0.0f);
}

Mesh mesh_sdf(const std::function<float(glm::vec3)>& f, Bounds box, float cell, const MeshSdfOptions& options) {
    TetMesher mesher(f, box, cell, options.mirror_x);
    Mesh mesh = mesher.run();
    if (mesh.indices.empty()) return {};
    std::vector<uint32_t> partner;
    if (options.mirror_x) {
        partner = mesher.mirror_partners();
        symmetrize(mesh.positions, partner);
    }
    relax(mesh, f, cell, options.relax_iterations, options.mirror_x ? &partner : nullptr);
    mesh.normals.resize(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v) mesh.normals[v] = sdf_normal(f, mesh.positions[v], 0.05f * cell);
    return mesh;
}

}  // namespace rs
