// The pose of a built rig as the skin sees it: the deform joints' world matrices and their
// skinning matrices, world(joint) * inverse(bind world(joint)), from an evaluated RigState.
// The one place that sequence is written: the viewport, the thumbnails, `rigstudio render`
// and the glTF export all call it.
#pragma once
#include "core/rig/rig.h"

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace rs {

// out[j] = the world matrix of skeleton joint j (out has one entry per joint). No allocation.
void joint_worlds(const Rig& rig, const RigState& state, std::span<glm::mat4> out);

// out[j] = world(j) * inverse_bind[j] (inverse_bind from inverse_bind_matrices(rig.skeleton),
// kept per build; out and inverse_bind have one entry per joint). No allocation.
void rig_skinning_matrices(const Rig& rig, const RigState& state, std::span<const glm::mat4> inverse_bind,
                           std::span<glm::mat4> out);

// The same, computing the inverse binds: for one-off callers (a thumbnail, a render).
std::vector<glm::mat4> rig_skinning_matrices(const Rig& rig, const RigState& state);

}  // namespace rs
