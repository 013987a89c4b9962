#include "core/geom/bvh.h"

#include <algorithm>
#include <array>
#include <limits>

namespace rs {

namespace {

constexpr uint32_t kLeafSize = 4;
constexpr int kBins = 12;
constexpr int kMaxSahDepth = 96;  // deeper nodes split at the median, so depth stays bounded
constexpr int kStackSize = 256;   // > kMaxSahDepth + log2(any triangle count)

float half_area(const glm::vec3& lo, const glm::vec3& hi) {
    const glm::vec3 d = glm::max(hi - lo, glm::vec3(0.0f));
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

// Moller-Trumbore returning the parameter of the crossing (or t_max for none).
float crossing_t(const glm::vec3& a, const glm::vec3& d, const glm::vec3& p0, const glm::vec3& e1, const glm::vec3& e2,
                 float t_min, float t_max) {
    const glm::vec3 pvec = glm::cross(d, e2);
    const float det = glm::dot(e1, pvec);
    if (det == 0.0f) return t_max;
    const float inv = 1.0f / det;
    const glm::vec3 tvec = a - p0;
    const float u = glm::dot(tvec, pvec) * inv;
    if (u < 0.0f || u > 1.0f) return t_max;
    const glm::vec3 qvec = glm::cross(tvec, e1);
    const float v = glm::dot(d, qvec) * inv;
    if (v < 0.0f || u + v > 1.0f) return t_max;
    const float t = glm::dot(e2, qvec) * inv;
    return t > t_min && t < t_max ? t : t_max;
}

// Slab test of the segment (origin a, inverse direction inv_d) against a box, within [t0, t1].
bool box_overlaps(const glm::vec3& a, const glm::vec3& inv_d, const glm::vec3& lo, const glm::vec3& hi, float t0, float t1) {
    const glm::vec3 ta = (lo - a) * inv_d, tb = (hi - a) * inv_d;
    const glm::vec3 tn = glm::min(ta, tb), tf = glm::max(ta, tb);
    const float enter = std::max(std::max(tn.x, tn.y), std::max(tn.z, t0));
    const float leave = std::min(std::min(tf.x, tf.y), std::min(tf.z, t1));
    return enter <= leave;
}

}  // namespace

TriangleBvh::TriangleBvh(std::span<const glm::vec3> positions, std::span<const uint32_t> indices) {
    const size_t n = indices.size() / 3;
    if (n == 0) return;
    std::vector<BuildItem> items(n);
    tris_.reserve(n);
    std::vector<Tri> source(n);
    for (size_t f = 0; f < n; ++f) {
        const glm::vec3 &p0 = positions[indices[3 * f]], &p1 = positions[indices[3 * f + 1]], &p2 = positions[indices[3 * f + 2]];
        source[f] = {p0, p1 - p0, p2 - p0, {indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]}};
        items[f] = {glm::min(p0, glm::min(p1, p2)), glm::max(p0, glm::max(p1, p2)), (p0 + p1 + p2) / 3.0f, uint32_t(f)};
    }
    nodes_.reserve(2 * n / kLeafSize + 1);
    build(items, 0, uint32_t(n), 0);
    // Leaves recorded triangle numbers in tris_[..].v[0] order; materialise them now.
    for (Tri& t : tris_) t = source[t.v[0]];
}

// Builds the subtree of items[begin, end) and returns its node index.
uint32_t TriangleBvh::build(std::vector<BuildItem>& items, uint32_t begin, uint32_t end, int depth) {
    const uint32_t index = uint32_t(nodes_.size());
    nodes_.push_back({});
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    glm::vec3 clo = lo, chi = hi;
    for (uint32_t i = begin; i < end; ++i) {
        lo = glm::min(lo, items[i].lo), hi = glm::max(hi, items[i].hi);
        clo = glm::min(clo, items[i].centroid), chi = glm::max(chi, items[i].centroid);
    }
    nodes_[index].lo = lo, nodes_[index].hi = hi;
    const glm::vec3 extent = chi - clo;
    if (end - begin <= kLeafSize || std::max(extent.x, std::max(extent.y, extent.z)) <= 0.0f) {
        nodes_[index].start = uint32_t(tris_.size());
        nodes_[index].count = end - begin;
        for (uint32_t i = begin; i < end; ++i) tris_.push_back({{}, {}, {}, {items[i].tri, 0, 0}});
        return index;
    }
    const uint32_t mid = sah_split(items, begin, end, clo, chi, depth);
    build(items, begin, mid, depth + 1);  // the left child is index + 1
    const uint32_t right = build(items, mid, end, depth + 1);
    nodes_[index].start = right;
    nodes_[index].count = 0;
    return index;
}

// Partitions items[begin, end) along the longest centroid axis at the cheapest of kBins - 1
// bin boundaries by the SAH (cost ~ area(left) * n_left + area(right) * n_right); returns the
// first item of the right side, always strictly inside (begin, end).
uint32_t TriangleBvh::sah_split(std::vector<BuildItem>& items, uint32_t begin, uint32_t end, const glm::vec3& clo,
                                const glm::vec3& chi, int depth) const {
    const glm::vec3 extent = chi - clo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    auto median = [&] {
        const uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                         [axis](const BuildItem& a, const BuildItem& b) { return a.centroid[axis] < b.centroid[axis]; });
        return mid;
    };
    if (depth > kMaxSahDepth) return median();  // only pathological input gets this deep
    const float scale = float(kBins) / extent[axis];
    std::array<uint32_t, kBins> count{};
    std::array<glm::vec3, kBins> blo, bhi;
    blo.fill(glm::vec3(std::numeric_limits<float>::max()));
    bhi.fill(glm::vec3(-std::numeric_limits<float>::max()));
    auto bin_of = [&](const BuildItem& it) { return std::min(kBins - 1, int((it.centroid[axis] - clo[axis]) * scale)); };
    for (uint32_t i = begin; i < end; ++i) {
        const int b = bin_of(items[i]);
        ++count[b];
        blo[b] = glm::min(blo[b], items[i].lo), bhi[b] = glm::max(bhi[b], items[i].hi);
    }
    // Sweep from the right for the right sides' costs, then from the left.
    std::array<float, kBins> right_cost{};
    glm::vec3 rlo(std::numeric_limits<float>::max()), rhi(-std::numeric_limits<float>::max());
    uint32_t rn = 0;
    for (int b = kBins - 1; b > 0; --b) {
        rlo = glm::min(rlo, blo[b]), rhi = glm::max(rhi, bhi[b]), rn += count[b];
        right_cost[b] = rn ? half_area(rlo, rhi) * float(rn) : 0.0f;
    }
    glm::vec3 llo(std::numeric_limits<float>::max()), lhi(-std::numeric_limits<float>::max());
    uint32_t ln = 0;
    float best = std::numeric_limits<float>::max();
    int best_bin = -1;
    for (int b = 1; b < kBins; ++b) {
        llo = glm::min(llo, blo[b - 1]), lhi = glm::max(lhi, bhi[b - 1]), ln += count[b - 1];
        if (ln == 0 || ln == end - begin) continue;
        const float cost = half_area(llo, lhi) * float(ln) + right_cost[b];
        if (cost < best) best = cost, best_bin = b;
    }
    if (best_bin < 0) return median();
    const auto split = std::partition(items.begin() + begin, items.begin() + end,
                                      [&](const BuildItem& it) { return bin_of(it) < best_bin; });
    const uint32_t mid = uint32_t(split - items.begin());
    return (mid == begin || mid == end) ? median() : mid;
}

// Walks the nodes the segment a -> b overlaps within [t_min, *t_max]; `visit(tri, t_max)` is
// called on each triangle not using skip_vertex and may shrink t_max (or return true to stop).
template <class Visit>
void TriangleBvh::traverse(const glm::vec3& a, const glm::vec3& b, float t_min, float& t_max, int skip_vertex, Visit visit) const {
    if (nodes_.empty()) return;
    glm::vec3 safe = b - a;
    for (int k = 0; k < 3; ++k)  // no 0 * inf = NaN in the slab test
        if (safe[k] == 0.0f) safe[k] = 1e-30f;
    const glm::vec3 inv_d = 1.0f / safe;
    const uint32_t skip = skip_vertex < 0 ? std::numeric_limits<uint32_t>::max() : uint32_t(skip_vertex);
    std::array<uint32_t, kStackSize> stack;
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if (!box_overlaps(a, inv_d, node.lo, node.hi, t_min, t_max)) continue;
        if (node.count == 0) {
            stack[top++] = node.start;
            stack[top++] = index + 1;
            continue;
        }
        for (uint32_t i = node.start; i < node.start + node.count; ++i) {
            const Tri& t = tris_[i];
            if (t.v[0] == skip || t.v[1] == skip || t.v[2] == skip) continue;
            if (visit(t, t_max)) return;
        }
    }
}

bool TriangleBvh::segment_blocked(const glm::vec3& a, const glm::vec3& b, float t_min, float t_max, int skip_vertex) const {
    bool blocked = false;
    const glm::vec3 d = b - a;
    traverse(a, b, t_min, t_max, skip_vertex, [&](const Tri& t, float& t_far) {
        blocked = crossing_t(a, d, t.p0, t.e1, t.e2, t_min, t_far) < t_far;
        return blocked;
    });
    return blocked;
}

float TriangleBvh::first_hit(const glm::vec3& a, const glm::vec3& b, float t_min, float t_max, int skip_vertex) const {
    const glm::vec3 d = b - a;
    traverse(a, b, t_min, t_max, skip_vertex, [&](const Tri& t, float& t_far) {
        t_far = crossing_t(a, d, t.p0, t.e1, t.e2, t_min, t_far);
        return false;
    });
    return t_max;
}

}  // namespace rs
