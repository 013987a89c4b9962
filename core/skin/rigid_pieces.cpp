#include "core/skin/rigid_pieces.h"

#include <algorithm>
#include <map>

namespace rs {

std::vector<RigidPiece> make_pieces_rigid(SkinWeights& weights, std::span<const int> piece_of_vertex, int piece_count, float share) {
    std::vector<RigidPiece> out;
    if (share <= 0.0f || piece_count <= 0) return out;
    const size_t slots = size_t(weights.slots);
    std::vector<std::map<int, double>> mass(static_cast<size_t>(piece_count));
    std::vector<double> total(size_t(piece_count), 0.0);
    for (size_t v = 0; v < piece_of_vertex.size(); ++v) {
        const int p = piece_of_vertex[v];
        if (p < 0 || p >= piece_count) continue;
        for (size_t k = 0; k < slots; ++k) {
            const float w = weights.weights[v * slots + k];
            if (w > 0.0f) mass[size_t(p)][weights.bones[v * slots + k]] += w, total[size_t(p)] += w;
        }
    }
    std::vector<int> bone_of(size_t(piece_count), -1);
    for (int p = 0; p < piece_count; ++p) {
        const auto& m = mass[size_t(p)];  // non-empty only with weight, so total > 0
        if (m.empty()) continue;
        // Ascending bones with a strict comparison: a tie goes to the first.
        const auto top = std::max_element(m.begin(), m.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
        const RigidPiece piece{p, top->first, float(top->second / total[size_t(p)])};
        if (piece.share >= share) bone_of[size_t(p)] = piece.bone, out.push_back(piece);
    }
    for (size_t v = 0; v < piece_of_vertex.size(); ++v) {
        const int p = piece_of_vertex[v];
        if (p < 0 || p >= piece_count || bone_of[size_t(p)] < 0) continue;
        for (size_t k = 0; k < slots; ++k) weights.bones[v * slots + k] = 0, weights.weights[v * slots + k] = 0.0f;
        weights.bones[v * slots] = uint16_t(bone_of[size_t(p)]), weights.weights[v * slots] = 1.0f;
    }
    return out;
}

}  // namespace rs
