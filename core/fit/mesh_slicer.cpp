// Slicing: a triangle whose vertices straddle the plane meets it in one segment, between the
// points where two of its edges cross (p = a + (b - a) t, t = (v - a_k) / (b_k - a_k)). The
// segments of a closed surface chain into closed curves; chaining by shared ends within `link`
// instead of by mesh edges also joins unwelded seams and separate pieces that touch.
#include "core/fit/mesh_slicer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace rs {

namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void unite(int a, int b) { parent[find(a)] = find(b); }
};

struct Segment {
    glm::vec3 a, b;
};

// The segment where triangle (p0, p1, p2) meets p[axis] == v, if it does.
bool cut_triangle(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, int axis, float v, Segment& out) {
    const glm::vec3* p[3] = {&p0, &p1, &p2};
    glm::vec3 hits[2];
    int n = 0;
    for (int e = 0; e < 3 && n < 2; ++e) {
        const glm::vec3& a = *p[e];
        const glm::vec3& b = *p[(e + 1) % 3];
        const bool a_below = a[axis] < v, b_below = b[axis] < v;
        if (a_below == b_below) continue;
        const float t = (v - a[axis]) / (b[axis] - a[axis]);
        hits[n++] = a + (b - a) * t;
    }
    if (n < 2) return false;
    out = {hits[0], hits[1]};
    return true;
}

bool boxes_overlap(const SliceCluster& a, const SliceCluster& b, int axis) {
    for (int k = 0; k < 3; ++k) {
        if (k == axis) continue;
        if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
    }
    return true;
}

SliceCluster merged(const SliceCluster& a, const SliceCluster& b) {
    SliceCluster m;
    m.length = a.length + b.length;
    m.centre = m.length > 0.0f ? (a.centre * a.length + b.centre * b.length) / m.length : 0.5f * (a.centre + b.centre);
    m.lo = glm::min(a.lo, b.lo);
    m.hi = glm::max(a.hi, b.hi);
    return m;
}

}  // namespace

MeshSlicer::MeshSlicer(const Mesh& mesh) : positions_(mesh.positions) {
    bool any = false;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::array<uint32_t, 3> tri{mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        if (tri[0] >= positions_.size() || tri[1] >= positions_.size() || tri[2] >= positions_.size()) continue;
        const glm::vec3 &a = positions_[tri[0]], &b = positions_[tri[1]], &c = positions_[tri[2]];
        if (!finite(a) || !finite(b) || !finite(c)) continue;
        if (glm::length(glm::cross(b - a, c - a)) <= 0.0f) continue;
        for (const glm::vec3* p : {&a, &b, &c}) {
            bounds_.min = any ? glm::min(bounds_.min, *p) : *p;
            bounds_.max = any ? glm::max(bounds_.max, *p) : *p;
            any = true;
        }
        tris_.push_back(tri);
    }
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<uint32_t> count(kBins + 1, 0);
        std::vector<std::pair<int, int>> span(tris_.size());
        for (size_t t = 0; t < tris_.size(); ++t) {
            float lo = positions_[tris_[t][0]][axis], hi = lo;
            for (int k = 1; k < 3; ++k) {
                lo = std::min(lo, positions_[tris_[t][k]][axis]);
                hi = std::max(hi, positions_[tris_[t][k]][axis]);
            }
            span[t] = {bin_of(axis, lo), bin_of(axis, hi)};
            for (int b = span[t].first; b <= span[t].second; ++b) ++count[b + 1];
        }
        std::partial_sum(count.begin(), count.end(), count.begin());
        bin_start_[axis] = count;
        bin_tris_[axis].resize(count.back());
        std::vector<uint32_t> fill(count.begin(), count.end() - 1);
        for (size_t t = 0; t < tris_.size(); ++t)
            for (int b = span[t].first; b <= span[t].second; ++b) bin_tris_[axis][fill[b]++] = static_cast<uint32_t>(t);
    }
}

int MeshSlicer::bin_of(int axis, float value) const {
    const float extent = bounds_.max[axis] - bounds_.min[axis];
    if (!(extent > 0.0f)) return 0;
    const int b = static_cast<int>((value - bounds_.min[axis]) / extent * kBins);
    return std::clamp(b, 0, kBins - 1);
}

std::vector<SliceCluster> MeshSlicer::slice(int axis, float value, float link) const {
    std::vector<Segment> segs;
    if (tris_.empty() || !(link > 0.0f) || !std::isfinite(value)) return {};
    const int b = bin_of(axis, value);
    for (uint32_t i = bin_start_[axis][b]; i < bin_start_[axis][b + 1]; ++i) {
        const auto& t = tris_[bin_tris_[axis][i]];
        Segment s;
        if (cut_triangle(positions_[t[0]], positions_[t[1]], positions_[t[2]], axis, value, s)) segs.push_back(s);
    }
    if (segs.empty()) return {};
    // Segment ends hashed into cells of side `link`: ends closer than `link` are in the same or
    // neighbouring cells.
    const auto key = [&](const glm::vec3& p, int du, int dv) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int64_t cu = static_cast<int64_t>(std::floor(p[u] / link)) + du;
        const int64_t cv = static_cast<int64_t>(std::floor(p[v] / link)) + dv;
        return (cu << 32) ^ (cv & 0xffffffff);
    };
    std::unordered_map<int64_t, std::vector<int>> cells;
    cells.reserve(segs.size() * 2);
    for (size_t i = 0; i < segs.size(); ++i) {
        cells[key(segs[i].a, 0, 0)].push_back(static_cast<int>(i));
        cells[key(segs[i].b, 0, 0)].push_back(static_cast<int>(i));
    }
    UnionFind uf(segs.size());
    const float link2 = link * link;
    for (size_t i = 0; i < segs.size(); ++i)
        for (const glm::vec3* end : {&segs[i].a, &segs[i].b})
            for (int du = -1; du <= 1; ++du)
                for (int dv = -1; dv <= 1; ++dv) {
                    const auto it = cells.find(key(*end, du, dv));
                    if (it == cells.end()) continue;
                    for (int j : it->second) {
                        const glm::vec3 da = segs[j].a - *end, db = segs[j].b - *end;
                        if (glm::dot(da, da) <= link2 || glm::dot(db, db) <= link2) uf.unite(static_cast<int>(i), j);
                    }
                }
    std::unordered_map<int, SliceCluster> by_root;
    for (size_t i = 0; i < segs.size(); ++i) {
        const auto [it, first] = by_root.try_emplace(uf.find(static_cast<int>(i)));
        SliceCluster& c = it->second;
        const float len = glm::length(segs[i].b - segs[i].a);
        const glm::vec3 lo = glm::min(segs[i].a, segs[i].b), hi = glm::max(segs[i].a, segs[i].b);
        c.lo = first ? lo : glm::min(c.lo, lo);
        c.hi = first ? hi : glm::max(c.hi, hi);
        c.centre += 0.5f * (segs[i].a + segs[i].b) * len;
        c.length += len;
    }
    std::vector<SliceCluster> out;
    for (auto& [root, c] : by_root) {
        if (!(c.length > 0.0f)) continue;
        c.centre /= c.length;
        out.push_back(c);
    }
    // Merge pieces whose boxes overlap in the plane until none do (few pieces: quadratic is fine).
    for (bool again = true; again;) {
        again = false;
        for (size_t i = 0; i < out.size() && !again; ++i)
            for (size_t j = i + 1; j < out.size() && !again; ++j)
                if (boxes_overlap(out[i], out[j], axis)) {
                    out[i] = merged(out[i], out[j]);
                    out.erase(out.begin() + static_cast<long>(j));
                    again = true;
                }
    }
    std::sort(out.begin(), out.end(), [](const SliceCluster& a, const SliceCluster& b) { return a.length > b.length; });
    return out;
}

}  // namespace rs
