// Binding a mesh to a built rig: the bones are the skeleton's deform joints (each from its
// joint to the child it aims at), weighted by compute_skin_weights; the forearm's twist joints
// then share the forearm's weight by position along it.
#pragma once
#include "core/rig/skeleton.h"
#include "core/skin/skin_weights.h"

#include <vector>

namespace rs {

// One bone per skeleton joint (bone index = joint index). Tips and twist joints are not
// weighted by the solve (deform = false); twist joints get theirs from the forearm.
std::vector<Bone> skeleton_bones(const Skeleton& skeleton);

// Splits each twisting bone's weight among the bone and its twist joints: a vertex at
// parameter t along the forearm (0 elbow, 1 wrist) gives weight by a hat function centred on
// each joint's place along it (elbow 0, twist k at k/3, and the last one holds to the wrist).
void share_twist_weights(const Skeleton& skeleton, const std::vector<glm::vec3>& positions, SkinWeights& weights);

// The weights of a mesh for a skeleton: compute_skin_weights on its bones with `params` (the
// rig's constants, rig_weight_params; options.params is not used), then the twist joints'
// share. Bone index = joint index.
SkinWeights bind_skin(const Mesh& mesh, const Skeleton& skeleton, const WeightOptions& options = {},
                      WeightReport* report = nullptr, const WeightParams& params = rig_weight_params());

// The inverse bind matrices (inverse rest world) of every joint.
std::vector<glm::mat4> inverse_bind_matrices(const Skeleton& skeleton);

}  // namespace rs
