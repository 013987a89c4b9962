// Triangle mesh of the zero level set of a field f (negative inside) by marching tetrahedra.
//
// The result is always a closed, oriented 2-manifold (possibly several components): every cube of
// a regular grid is split into six tetrahedra around one body diagonal, which makes the face
// diagonals of neighbouring cubes agree, each grid edge owns at most one vertex, field values of
// exactly 0 are nudged outside, and the grid's outer layer is forced outside. Thin features below
// about two cells may be lost or pinched into separate pieces; choose `cell` accordingly.
#pragma once
#include "core/mesh/mesh.h"

#include <functional>

namespace rs {

struct MeshSdfOptions {
    // Rounds of tangential Laplacian smoothing, each followed by projection back onto f = 0.
    // They even out the slivers marching tetrahedra leaves, without changing connectivity.
    int relax_iterations = 0;
    // Treat f as symmetric about x = 0 (f(-x, y, z) == f(x, y, z)) and return a mesh that is
    // exactly mirror symmetric, vertex for vertex.
    bool mirror_x = false;
};

// Meshes f inside `box` (grown to whole cells of size `cell`; the grid is anchored at the
// origin and its tetrahedra are mirrored across x = 0). Triangles wind counter-clockwise seen
// from outside; normals are the normalised gradient of f. Returns an empty mesh when f has no
// inside in the box.
Mesh mesh_sdf(const std::function<float(glm::vec3)>& f, Bounds box, float cell,
              const MeshSdfOptions& options = {});

// Normalised central-difference gradient of f at p, step h.
glm::vec3 sdf_normal(const std::function<float(glm::vec3)>& f, glm::vec3 p, float h);

}  // namespace rs
