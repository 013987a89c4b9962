// Small meshes and bones with exact answers for the skin weights tests.
#pragma once
#include "core/skin/skin_weights.h"

#include <string>

namespace rs::test {

// A closed box from -h to h around `offset` (8 vertices, 12 triangles facing out).
Mesh box(glm::vec3 h, glm::vec3 offset = glm::vec3(0.0f));
// A box subdivided n x n on each face (welded), so heat has room to diffuse.
Mesh fine_box(glm::vec3 h, int n, glm::vec3 offset = glm::vec3(0.0f));
Mesh merged(const Mesh& a, const Mesh& b);
// Every triangle gets its own three vertices (as a flat-shaded export would write them).
Mesh unwelded(const Mesh& m);
Bone bone(const std::string& name, glm::vec3 head, glm::vec3 tail, bool deform = true);
// The weight of bone b at vertex v (0 when not among its influences).
float weight_of(const SkinWeights& w, size_t v, int b);

}  // namespace rs::test
