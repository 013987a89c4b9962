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
    // A cell of at least 2 tolerance, and large enough for 2^21 cells to span the points.
    const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    cell_ = std::max({2.0f * tolerance_, extent / float(kCells / 2), 1e-30f});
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
    const glm::vec3 u = (q - origin_) / cell_;
    int64_t c[3][2];
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(u[a])) return 0;
        const float f = std::floor(u[a]);
        c[a][0] = int64_t(f);
        c[a][1] = u[a] - f < 0.5f ? c[a][0] - 1 : c[a][0] + 1;
    }
    int count = 0;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) {
                const int64_t cx = c[0][x], cy = c[1][y], cz = c[2][z];
                if (cx < 0 || cy < 0 || cz < 0 || cx >= kCells || cy >= kCells || cz >= kCells) continue;
                keys[count++] = pack(cx, cy, cz);
            }
    return count;
}

uint32_t PointGrid::find(uint64_t key) const {
    for (uint64_t slot = mix(key) & mask_;; slot = (slot + 1) & mask_) {
        if (table_keys_[slot] == key + 1) return table_runs_[slot];
        if (table_keys_[slot] == 0) return kEmpty;
    }
}

}  // namespace rs
