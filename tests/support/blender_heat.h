// Blender 3.4's own automatic weights (bone heat) on a mesh and a bone list, by running
// tools/blender/bone_heat.py headless: the reference of the posed-deformation test where a
// character has no artist weights. A missing Blender is a problem reported, not a skip:
// scripts/setup.sh installs it.
#pragma once
#include "core/mesh/mesh.h"
#include "core/skin/skin_weights.h"

#include <string>
#include <vector>

namespace rs::test {

struct BlenderInput {
    const Mesh* mesh;
    std::vector<Bone> bones;
};

struct BlenderWeights {
    std::string problem;               // empty when Blender ran
    std::vector<SkinWeights> weights;  // per input; bone index = index in its bone list
};

// One Blender run over every input (starting Blender is most of the time). The weights are
// pruned as ours are (4 influences, WeightParams::prune); vertices Blender leaves unweighted
// go to bone 0.
BlenderWeights blender_bone_heat(const std::vector<BlenderInput>& inputs);

}  // namespace rs::test
