// Skeletons and weights exchanged with other tools (the formats of shared/assets/README.md):
// NAME.skel.json in: {"joints": [{"name", "parent" (index, -1 root), "head", "tail", "deform"}]}
// weights out: {"bones": [names], "vertex_order": "original", "weights": [per vertex
// [[bone_index, weight], ...]], "positions": [per vertex [x, y, z]]}.
#pragma once
#include "core/skin/skin_weights.h"

#include <string>
#include <vector>

namespace rs {

// Throws InputError naming the file and the problem (missing fields, NaN, bad parents).
std::vector<Bone> load_skeleton_bones(const std::string& path);

std::string weights_json(const std::vector<Bone>& bones, const SkinWeights& weights, const std::vector<glm::vec3>& positions);
void save_weights_file(const std::string& path, const std::vector<Bone>& bones, const SkinWeights& weights,
                       const std::vector<glm::vec3>& positions);  // atomic

// The artist weights file read back as dense per-vertex (bone name, weight) lists, for
// comparing with ours. Vertices whose entry is null get an empty list.
std::vector<std::vector<std::pair<std::string, float>>> load_weights_by_name(const std::string& path);

// Mean over vertices of sum over bones |a - b| (0 identical, 2 disjoint), bones matched by
// name; vertices with no weights in `reference` are left out. Throws std::invalid_argument when
// the two lists differ in length or the reference weights no vertex (never a silent 0).
double mean_l1_distance(const std::vector<std::vector<std::pair<std::string, float>>>& ours,
                        const std::vector<std::vector<std::pair<std::string, float>>>& reference);

// Our weights as the same dense lists by bone name.
std::vector<std::vector<std::pair<std::string, float>>> weights_by_name(const std::vector<Bone>& bones, const SkinWeights& w);

}  // namespace rs
