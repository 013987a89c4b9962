#include "core/skin/joint_heat.h"

namespace rs {

std::vector<float> joint_heat(const SkinWeights& weights, int joint) {
    std::vector<float> heat;
    if (joint < 0) return heat;
    heat.assign(weights.vertex_count(), 0.0f);
    for (size_t v = 0; v < heat.size(); ++v)
        for (int i = 0; i < weights.slots; ++i)
            if (weights.bones[v * weights.slots + i] == joint) heat[v] += weights.weights[v * weights.slots + i];
    return heat;
}

}  // namespace rs
