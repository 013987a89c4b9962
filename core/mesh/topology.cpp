#include "core/mesh/topology.h"

#include <cstring>
#include <unordered_map>

namespace rs {

namespace {
struct PositionKey {
    uint32_t bits[3];
    bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        return (size_t(k.bits[0]) * 73856093u) ^ (size_t(k.bits[1]) * 19349663u) ^ (size_t(k.bits[2]) * 83492791u);
    }
};
PositionKey key_of(glm::vec3 p) {
    p += glm::vec3(0.0f);  // -0.0 + 0.0 = +0.0: both zeros weld
    PositionKey k;
    std::memcpy(k.bits, &p, sizeof k.bits);
    return k;
}
}  // namespace

Topology build_topology(const Mesh& mesh) {
    Topology t;
    std::unordered_map<PositionKey, int, PositionHash> seen;
    t.welded_of.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const auto [it, inserted] = seen.emplace(key_of(p), int(t.mesh.n_vertices()));
        if (inserted) t.mesh.add_vertex(TriMesh::Point(p.x, p.y, p.z));
        t.welded_of[i] = it->second;
    }
    t.welded_positions = t.mesh.n_vertices();
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
        int v[3];
        for (int k = 0; k < 3; ++k) v[k] = t.welded_of[mesh.indices[f + k]];
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
            ++t.degenerate_faces;
            continue;
        }
        TriMesh::VertexHandle h[3] = {TriMesh::VertexHandle(v[0]), TriMesh::VertexHandle(v[1]), TriMesh::VertexHandle(v[2])};
        if (t.mesh.add_face(h[0], h[1], h[2]).is_valid()) continue;
        for (auto& vh : h) vh = t.mesh.add_vertex(t.mesh.point(vh));
        t.mesh.add_face(h[0], h[1], h[2]);
        ++t.nonmanifold_faces;
    }
    return t;
}

std::vector<int> connected_components(const TriMesh& mesh, int& count) {
    std::vector<int> label(mesh.n_vertices(), -1);
    count = 0;
    std::vector<int> stack;
    for (size_t seed = 0; seed < mesh.n_vertices(); ++seed) {
        if (label[seed] >= 0 || mesh.is_isolated(TriMesh::VertexHandle(int(seed)))) continue;
        label[seed] = count;
        stack.assign(1, int(seed));
        while (!stack.empty()) {
            const auto v = TriMesh::VertexHandle(stack.back());
            stack.pop_back();
            for (auto n : mesh.vv_range(v))
                if (label[n.idx()] < 0) {
                    label[n.idx()] = count;
                    stack.push_back(n.idx());
                }
        }
        ++count;
    }
    return label;
}

}  // namespace rs
