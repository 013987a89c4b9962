#include "core/export/export_weights.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace rs {

ExportWeights export_weights(const SkinWeights& in, const ExportSkeleton& skeleton, int slots) {
    ExportWeights out;
    out.weights.slots = slots;
    const size_t n = in.vertex_count();
    out.weights.bones.assign(n * size_t(slots), 0);
    out.weights.weights.assign(n * size_t(slots), 0.0f);
    std::vector<std::pair<int, double>> merged;  // (exported joint, weight), one entry per joint
    for (size_t v = 0; v < n; ++v) {
        merged.clear();
        bool moved = false;
        for (int k = 0; k < in.slots; ++k) {
            const float w = in.weights[v * in.slots + k];
            const int bone = in.bones[v * in.slots + k];
            if (!(w > 0.0f) || bone >= int(skeleton.exported.size())) continue;
            const int joint = skeleton.exported[bone] >= 0 ? skeleton.exported[bone] : 0;
            moved |= skeleton.exported[bone] < 0 || skeleton.joints[joint] != bone;
            auto it = std::find_if(merged.begin(), merged.end(), [&](const auto& m) { return m.first == joint; });
            if (it == merged.end()) merged.emplace_back(joint, w);
            else it->second += w;
        }
        out.moved_vertices += moved;
        if (merged.empty()) {  // glTF needs weights summing to 1: the root holds the vertex
            ++out.unweighted_vertices;
            merged.emplace_back(0, 1.0);
        }
        // Largest first; ties to the lower joint so mirror-symmetric inputs stay symmetric.
        std::sort(merged.begin(), merged.end(), [](const auto& a, const auto& b) {
            return a.second != b.second ? a.second > b.second : a.first < b.first;
        });
        if (int(merged.size()) > slots) {
            ++out.pruned_vertices;
            merged.resize(size_t(slots));
        }
        double total = 0.0;
        for (const auto& m : merged) total += m.second;
        for (size_t k = 0; k < merged.size(); ++k) {
            out.weights.bones[v * slots + k] = uint16_t(merged[k].first);
            out.weights.weights[v * slots + k] = float(merged[k].second / total);
        }
    }
    return out;
}

}  // namespace rs
