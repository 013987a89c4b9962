// Pruning dense per-vertex weights to a fixed number of influences.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>
#include "core/mesh/vertex_weights.h"

namespace rs {

// Keeps the `slots` largest weights of a dense per-vertex list, renormalised (ties broken by
// the lower bone index, so symmetric inputs stay symmetric).
void prune_and_normalize(const std::vector<std::pair<int, float>>& dense, int slots, uint16_t* bones_out, float* weights_out,
                         float prune = 0.01f);

}  // namespace rs
