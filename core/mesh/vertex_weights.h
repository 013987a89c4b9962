// Per-vertex skin influences, the data every layer passes around: computed by core/skin,
// read from files by the loaders, written by the exporters.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rs {

// Weights with a fixed number of slots per vertex, sorted by weight (largest first); unused
// slots have bone 0 and weight 0. Every vertex's weights are >= 0 and sum to 1.
struct SkinWeights {
    int slots = 4;                  // influences per vertex: 4 (default) or 8
    std::vector<uint16_t> bones;    // vertex_count * slots, indices into the bone list
    std::vector<float> weights;     // vertex_count * slots
    size_t vertex_count() const { return slots ? weights.size() / size_t(slots) : 0; }
};

}  // namespace rs
