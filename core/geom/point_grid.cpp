#include "core/geom/point_grid.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

constexpr int kBits = 21;  // cell coordinates per axis in [0, 2^21): keys pack into 63 bits
constexpr int64_t kCells = int64_t(1) << kBits;

uint64_t pack(int64_t x, int64_t y, int64_t z) { return uint64_t(x) | uint64_t(y) << kBits | uint64_t(z) << (2 * kBits); }

uint64_t mix(uint64_t k) {  // splitmix64's finaliser: spreads neighbouring keys over the table
    k ^= k >> 30, k *= 0xbf58476d1ce4e5b9ull;
    k ^= k >> 27, k *= 0x94d049bb133111ebull;
    return k ^ (k >> 31);
}

}  // namespace

PointGrid::PointGrid(std::span<const glm::vec3> points, float tolerance) : points_(points), tolerance_(std::max(tolerance, 0.0f)) {
    glm::vec3 lo(0.0f), hi(0.0f);
    if (!points.empty()) lo = hi = points[0];
    for (const glm::vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    origin_ = lo;
    // A cell of 8 tolerances (at least 2 keep the ball within 2 cells per axis), and large
    // enough for 2^21 cells to span the points.
    const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    cell_ = std::max({8.0f * tolerance_, extent / float(kCells / 2), 1e-30f});
    std::vector<std::pair<uint64_t, uint32_t>> keyed(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::vec3 u = glm::floor((points[i] - origin_) / cell_);
        keyed[i] = {pack(int64_t(u.x), int64_t(u.y), int64_t(u.z)), uint32_t(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    order_.resize(points.size());
    size_t runs = 0;
    for (size_t i = 0; i < keyed.size(); ++i) {
        order_[i] = keyed[i].second;
        if (i == 0 || keyed[i].first != keyed[i - 1].first) ++runs;
    }
    size_t capacity = 16;
    while (capacity < 2 * runs) capacity *= 2;
    mask_ = capacity - 1;
    table_keys_.assign(capacity, 0), table_runs_.assign(capacity, kEmpty);
    start_.reserve(runs + 1);
    for (size_t i = 0; i < keyed.size(); ++i) {
        if (i > 0 && keyed[i].first == keyed[i - 1].first) continue;
        uint64_t slot = mix(keyed[i].first) & mask_;
        while (table_keys_[slot] != 0) slot = (slot + 1) & mask_;
        table_keys_[slot] = keyed[i].first + 1, table_runs_[slot] = uint32_t(start_.size());
        start_.push_back(uint32_t(i));
    }
    start_.push_back(uint32_t(keyed.size()));
}

int PointGrid::cells_around(const glm::vec3& q, uint64_t* keys) const {
    // Per axis the cells that [q - tolerance, q + tolerance] overlaps: one or two.
    int64_t first[3], last[3];
    for (int a = 0; a < 3; ++a) {
        const float lo = (q[a] - tolerance_ - origin_[a]) / cell_, hi = (q[a] + tolerance_ - origin_[a]) / cell_;
        if (!(lo < float(kCells)) || !(hi >= 0.0f)) return 0;  // also NaN
        first[a] = std::max<int64_t>(0, int64_t(std::floor(lo)));
        last[a] = std::min<int64_t>(kCells - 1, std::min(first[a] + 1, int64_t(std::floor(hi))));
    }
    int count = 0;
    for (int64_t z = first[2]; z <= last[2]; ++z)
        for (int64_t y = first[1]; y <= last[1]; ++y)
            for (int64_t x = first[0]; x <= last[0]; ++x) keys[count++] = pack(x, y, z);
    return count;
}

uint32_t PointGrid::find(uint64_t key) const {
    for (uint64_t slot = mix(key) & mask_;; slot = (slot + 1) & mask_) {
        if (table_keys_[slot] == key + 1) return table_runs_[slot];
        if (table_keys_[slot] == 0) return kEmpty;
    }
}

}  // namespace rs
