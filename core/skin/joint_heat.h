// One joint's skin weights as a heat map: what the viewport's "(weights)" entries and
// `rigstudio render --heat` colour (blue 0, red 1).
#pragma once
#include "core/skin/skin_weights.h"

#include <vector>

namespace rs {

// Per vertex, the sum of the weights the vertex gives `joint` (bone index = joint index).
// Empty for joint < 0.
std::vector<float> joint_heat(const SkinWeights& weights, int joint);

}  // namespace rs
