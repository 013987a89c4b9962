// prune_and_normalize (declared in core/skin/skin_weights.h): a vertex's dense weights ->
// its `slots` largest, pruned of tiny ones and renormalised to sum to 1.
//
// Steps, for one vertex's list of (bone, weight):
//  1. Entries naming the same bone are summed; NaN and negative weights count as 0.
//  2. Sort by weight, largest first; equal weights by the lower bone index, so a symmetric
//     input keeps its symmetry in the order (and in which entries survive step 4).
//  3. Weights below `prune` (WeightParams::prune) of the total are dropped: they are the long, smooth tails of heat
//     diffusion that an artist would never paint, and keeping them would only spread each
//     vertex over bones that barely move it. The largest weight always survives.
//  4. At most the first `slots` entries are kept. A near-tie across the cut (the first entry
//     left out within 1% of the last one kept) is dropped whole, unless that would drop
//     everything: on a mirror-plane vertex a left bone and its right twin weigh the same up to
//     round-off, and keeping one of them would break the symmetry of the result.
//  5. The kept entries are divided by their sum. Unused slots get bone 0, weight 0. With
//     nothing positive at all, the first listed bone (or bone 0) gets 1, so the result is
//     always a partition of unity.
#include "core/skin/prune_weights.h"
#include "core/skin/skin_weights.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {
constexpr float kTie = 0.01f;    // relative difference below which two weights tie at the cut
}

void prune_and_normalize(const std::vector<std::pair<int, float>>& dense, int slots, uint16_t* bones_out, float* weights_out,
                         float prune) {
    std::vector<std::pair<int, float>> w;
    w.reserve(dense.size());
    for (auto [bone, weight] : dense) {
        const float value = std::isfinite(weight) && weight > 0.0f ? weight : 0.0f;
        auto same = std::find_if(w.begin(), w.end(), [bone](const auto& e) { return e.first == bone; });
        if (same != w.end()) same->second += value;
        else w.emplace_back(bone, value);
    }
    std::sort(w.begin(), w.end(), [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
    double total = 0.0;
    for (const auto& e : w) total += e.second;
    size_t keep = 0;
    while (keep < w.size() && keep < size_t(slots) && (keep == 0 || w[keep].second >= prune * total)) ++keep;
    if (keep < w.size() && keep > 0 && w[keep].second > 0.0f && w[keep].second >= (1.0f - kTie) * w[keep - 1].second) {
        size_t first = keep - 1;  // the start of the tie group among the kept
        while (first > 0 && w[first - 1].second <= w[keep - 1].second * (1.0f + kTie)) --first;
        if (first > 0) keep = first;
    }
    double kept = 0.0;
    for (size_t i = 0; i < keep; ++i) kept += w[i].second;
    for (int s = 0; s < slots; ++s) bones_out[s] = 0, weights_out[s] = 0.0f;
    if (kept <= 0.0) {
        bones_out[0] = uint16_t(dense.empty() ? 0 : std::max(0, dense.front().first));
        weights_out[0] = 1.0f;
        return;
    }
    for (size_t i = 0; i < keep; ++i) bones_out[i] = uint16_t(w[i].first), weights_out[i] = float(w[i].second / kept);
}

}  // namespace rs
