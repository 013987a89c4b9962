#include "support/weight_meshes.h"

#include <map>
#include <tuple>

namespace rs::test {

// A closed box from -h to h around `offset` (8 vertices, 12 triangles facing out).
Mesh box(glm::vec3 h, glm::vec3 offset) {
    Mesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(offset + glm::vec3(i & 1 ? h.x : -h.x, i & 2 ? h.y : -h.y, i & 4 ? h.z : -h.z));
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

// A box subdivided n x n on each face (welded), so heat has room to diffuse.
Mesh fine_box(glm::vec3 h, int n, glm::vec3 offset) {
    Mesh m;
    std::map<std::tuple<int, int, int>, uint32_t> index;
    auto vertex = [&](int i, int j, int k) {
        const auto key = std::make_tuple(i, j, k);
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        m.positions.push_back(offset + h * (glm::vec3(i, j, k) * (2.0f / float(n)) - 1.0f));
        return index[key] = uint32_t(m.positions.size() - 1);
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b) {
                    auto at = [&](int u, int v) {
                        int c[3];
                        c[axis] = side * n, c[(axis + 1) % 3] = u, c[(axis + 2) % 3] = v;
                        return vertex(c[0], c[1], c[2]);
                    };
                    const uint32_t q[4] = {at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)};
                    if (side == 1) m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
                    else m.indices.insert(m.indices.end(), {q[0], q[2], q[1], q[0], q[3], q[2]});
                }
    return m;
}

Mesh merged(const Mesh& a, const Mesh& b) {
    Mesh m = a;
    const uint32_t base = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    for (uint32_t i : b.indices) m.indices.push_back(base + i);
    return m;
}

// Every triangle gets its own three vertices (as a flat-shaded export would write them).
Mesh unwelded(const Mesh& m) {
    Mesh out;
    for (uint32_t i : m.indices) {
        out.indices.push_back(uint32_t(out.positions.size()));
        out.positions.push_back(m.positions[i]);
    }
    return out;
}

Bone bone(const std::string& name, glm::vec3 head, glm::vec3 tail, bool deform) {
    Bone b;
    b.name = name, b.head = head, b.tail = tail, b.deform = deform;
    return b;
}

float weight_of(const SkinWeights& w, size_t v, int b) {
    for (int s = 0; s < w.slots; ++s)
        if (w.bones[v * size_t(w.slots) + size_t(s)] == b && w.weights[v * size_t(w.slots) + size_t(s)] > 0.0f)
            return w.weights[v * size_t(w.slots) + size_t(s)];
    return 0.0f;
}

}  // namespace rs::test
