// The welded surface beside the original vertices: glTF and OBJ files split a vertex at every
// UV or normal seam; geometry work (Laplacians, connectivity, heat) needs those welded back.
#pragma once
#include "core/mesh/mesh.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <vector>

namespace rs {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

struct Topology {
    TriMesh mesh;                    // welded, one OpenMesh vertex per distinct position
    std::vector<int> welded_of;      // original vertex -> OpenMesh vertex index
    size_t welded_positions = 0;     // distinct positions (before any non-manifold split)
    size_t degenerate_faces = 0;     // triangles with a repeated welded vertex: left out
    size_t nonmanifold_faces = 0;    // triangles OpenMesh could not attach: given own vertices
};

// Welds vertices with bit-identical positions and builds the half-edge mesh. Never fails: a
// triangle that would make an edge non-manifold gets its own copies of its vertices, so it is
// kept (disconnected) rather than lost.
Topology build_topology(const Mesh& mesh);

// Connected pieces of the welded surface: label per OpenMesh vertex (-1 for a vertex no
// triangle uses), and the count.
std::vector<int> connected_components(const TriMesh& mesh, int& count);

}  // namespace rs
