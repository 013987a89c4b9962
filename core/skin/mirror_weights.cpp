#include "core/skin/mirror_weights.h"

#include "core/base/parallel_for.h"
#include "core/geom/point_grid.h"

#include <algorithm>
#include <cmath>

namespace rs {

std::vector<int> mirror_points(std::span<const glm::vec3> points, float tolerance) {
    const PointGrid grid(points, tolerance);
    std::vector<int> out(points.size(), -1);
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::vec3 image(-points[i].x, points[i].y, points[i].z);
        float best = tolerance;
        grid.near(image, [&](uint32_t j) {  // the nearest, the lowest index among equals
            const float d = glm::length(points[j] - image);
            if (d < best || (d == best && (out[i] < 0 || int(j) < out[i]))) best = d, out[i] = int(j);
        });
    }
    return out;
}

std::vector<int> mirror_bones(const std::vector<Bone>& bones, float tolerance) {
    auto image = [](glm::vec3 p) { return glm::vec3(-p.x, p.y, p.z); };
    std::vector<int> out(bones.size(), -1);
    for (size_t i = 0; i < bones.size(); ++i) {
        float best = tolerance;
        for (size_t j = 0; j < bones.size(); ++j) {
            if (bones[j].deform != bones[i].deform) continue;
            const float d = std::max(glm::length(bones[j].head - image(bones[i].head)), glm::length(bones[j].tail - image(bones[i].tail)));
            if (d <= best) best = d, out[i] = int(j);
        }
    }
    return out;
}

bool symmetrize_weights(std::vector<std::vector<std::pair<int, float>>>& dense, const std::vector<int>& vertex_mirror,
                        const std::vector<int>& bone_mirror, int threads) {
    for (const auto& list : dense)
        for (auto [bone, weight] : list)
            if (bone_mirror[size_t(bone)] < 0) return false;
    std::vector<std::vector<std::pair<int, float>>> out(dense.size());
    parallel_for(dense.size(), threads, [&](size_t begin, size_t end) {
        for (size_t v = begin; v < end; ++v) {
            const int m = vertex_mirror[v];
            if (m < 0) {
                out[v] = dense[v];
                continue;
            }
            out[v].reserve(dense[v].size() + dense[size_t(m)].size());
            for (auto [bone, weight] : dense[v]) out[v].emplace_back(bone, 0.5f * weight);
            for (auto [bone, weight] : dense[size_t(m)]) out[v].emplace_back(bone_mirror[size_t(bone)], 0.5f * weight);
            // Merge entries of the same bone, in bone order so that the result does not depend
            // on which side was listed first.
            std::sort(out[v].begin(), out[v].end());
            size_t k = 0;
            for (size_t i = 0; i < out[v].size(); ++i) {
                if (k > 0 && out[v][k - 1].first == out[v][i].first) out[v][k - 1].second += out[v][i].second;
                else out[v][k++] = out[v][i];
            }
            out[v].resize(k);
        }
    });
    dense = std::move(out);
    return true;
}

}  // namespace rs
