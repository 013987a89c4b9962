// Skin weights in an export's joint indices, game-safe: a fixed number of slots per vertex
// (4, or 8 for JOINTS_0/1 and WEIGHTS_0/1), largest first, each vertex summing to 1, no joint
// twice, and unused slots at joint 0 with weight 0 (as glTF asks).
#pragma once
#include "core/export/export_skeleton.h"
#include "core/skin/skin_weights.h"

#include <cstddef>

namespace rs {

struct ExportWeights {
    SkinWeights weights;          // bones are exported joint indices
    size_t pruned_vertices = 0;   // had more influences than slots: the smallest were dropped
    size_t unweighted_vertices = 0;  // had no weight at all: bound fully to the root joint
    size_t moved_vertices = 0;    // had weight on a joint that is not exported (moved to its deform ancestor)
};

// Maps `weights` (bone index = skeleton joint) to the exported joints with `slots` slots.
ExportWeights export_weights(const SkinWeights& weights, const ExportSkeleton& skeleton, int slots);

}  // namespace rs
