// Automatic skin weights by bone heat diffusion (Baran and Popovic 2007); the method and every
// hard case are described at the top of heat_weights.cpp.
#pragma once
#include "core/skin/skin_weights.h"

namespace rs {

// Never fails on a mesh load_mesh accepts: every vertex ends weighted. Throws
// std::invalid_argument when there is no deform bone, WeightsCancelled when cancelled.
SkinWeights compute_skin_weights(const Mesh& mesh, const std::vector<Bone>& bones, const WeightOptions& options = {},
                                 WeightReport* report = nullptr);

}  // namespace rs
