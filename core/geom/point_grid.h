// Points within a distance of a query, for welding (positions closer than a tolerance are one
// vertex) and for mirror images (the point at (-x, y, z)), on meshes of a few hundred thousand
// vertices.
//
// The points are bucketed in a uniform grid whose cell is eight times the tolerance, so the
// ball of radius `tolerance` about a query reaches into a neighbouring cell along an axis only
// when the query lies in the outer eighth of its cell on that side: about two cells per query
// on average, never more than eight. The cells are the runs of the points sorted by cell key,
// found through an open-addressing hash table, in flat arrays.
#pragma once
#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rs {

class PointGrid {
public:
    PointGrid(std::span<const glm::vec3> points, float tolerance);

    // Calls f(index) for every point within `tolerance` of q (distance <= tolerance), in no
    // particular order.
    template <class F>
    void near(const glm::vec3& q, F&& f) const {
        scan(q, [&](uint32_t i) {
            f(i);
            return false;
        });
    }
    // Whether any point lies within `tolerance` of q: the scan stops at the first (a cell of a
    // dense mesh holds thousands of points).
    bool any_near(const glm::vec3& q) const {
        return scan(q, [](uint32_t) { return true; });
    }

private:
    static constexpr uint32_t kEmpty = 0xffffffffu;
    int cells_around(const glm::vec3& q, uint64_t* keys) const;
    // Calls stop(index) for the points within `tolerance` of q until it returns true; whether it did.
    template <class F>
    bool scan(const glm::vec3& q, F&& stop) const {
        uint64_t keys[8];
        const int count = cells_around(q, keys);
        for (int k = 0; k < count; ++k) {
            const uint32_t slot = find(keys[k]);
            if (slot == kEmpty) continue;
            for (uint32_t i = start_[slot]; i < start_[slot + 1]; ++i)
                if (glm::length(points_[order_[i]] - q) <= tolerance_ && stop(order_[i])) return true;
        }
        return false;
    }
    uint32_t find(uint64_t key) const;  // the run of the cell, or kEmpty

    std::span<const glm::vec3> points_;
    float tolerance_ = 0.0f, cell_ = 1.0f;
    glm::vec3 origin_{0.0f};
    std::vector<uint32_t> order_;   // point indices sorted by cell key
    std::vector<uint32_t> start_;   // per run r: its first position in order_ (start_[r + 1]: its end)
    std::vector<uint64_t> table_keys_;  // open addressing: cell key + 1 (0: empty)
    std::vector<uint32_t> table_runs_;  // the run of that key
    uint64_t mask_ = 0;
};

}  // namespace rs
