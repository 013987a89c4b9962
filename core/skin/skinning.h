// Deforming the mesh by the skeleton: linear blend skinning (LBS) and dual-quaternion
// skinning (DQS, which keeps volume on twisting forearms). Skinning matrices are
// world(joint) * inverse(bind world(joint)). Plain spans in and out, no allocation
// (ozz-animation's SkinningJob); the same weights drive the vertex shader.
#pragma once
#include "core/skin/skin_weights.h"

#include <glm/glm.hpp>
#include <span>

namespace rs {

// out[j] = world[j] * inverse_bind[j].
void skinning_matrices(std::span<const glm::mat4> world, std::span<const glm::mat4> inverse_bind, std::span<glm::mat4> out);

// p' = sum_k w_k M_{b_k} p;  n' = normalize(sum_k w_k R_{b_k} n) (rigid joints: no inverse
// transpose needed). `normals` and `out_normals` may be empty.
void skin_linear(const SkinWeights& weights, std::span<const glm::mat4> matrices, std::span<const glm::vec3> positions,
                 std::span<const glm::vec3> normals, std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

// Blends unit dual quaternions (Kavan et al. 2007), each flipped to the first influence's
// hemisphere, normalised, then applied: rotations never collapse the skin when joints twist.
void skin_dual_quaternion(const SkinWeights& weights, std::span<const glm::mat4> matrices, std::span<const glm::vec3> positions,
                          std::span<const glm::vec3> normals, std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

}  // namespace rs
