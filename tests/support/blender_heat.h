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

struct BlenderWeights {
    std::string problem;  // empty when Blender ran
    SkinWeights weights;  // bone index = index in the bone list, pruned to `slots` as ours are
};

// One Blender run. Vertices Blender leaves unweighted go to bone 0.
BlenderWeights blender_bone_heat(const Mesh& mesh, const std::vector<Bone>& bones, int slots = 4);

}  // namespace rs::test
