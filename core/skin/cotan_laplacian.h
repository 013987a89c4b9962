// The cotangent Laplacian of a triangle mesh, made robust to what real character meshes hold:
// non-manifold edges and vertices, open boundaries, needle and zero-area triangles. It is the
// "tufted" intrinsic Delaunay Laplacian of Sharp and Crane, "A Laplacian for Nonmanifold
// Triangle Meshes" (SGP 2020):
//
//  1. Mollify: every edge length l gets l + delta, with delta the smallest shift that makes
//     each triangle satisfy its triangle inequalities by at least eps = 1e-6 * mean edge
//     length, so no triangle has zero area (a zero-area triangle's cotangents are infinite).
//  2. Tufted cover: every triangle is taken twice, once per side, and around each edge the k
//     triangles on it are sorted by angle about the edge and each side is glued to the facing
//     side of the next triangle. The cover is a closed, oriented, manifold surface for ANY
//     triangle soup: a boundary edge glues a triangle's front to its own back, a manifold edge
//     gives the usual gluing twice, a non-manifold fin gets glued into the sheets beside it.
//  3. Intrinsic Delaunay: edges of the cover are flipped (intrinsically: only edge lengths
//     change, laid out in the plane of their two triangles) until every edge has opposite
//     angles alpha + beta <= pi, i.e. cot(alpha) + cot(beta) >= 0. Needle and obtuse triangles
//     disappear from the Laplacian, and every edge weight is non-negative, so -L + (positive
//     diagonal) is an M-matrix: its inverse is non-negative and harmonic functions obey the
//     maximum principle (heat weights stay in [0, 1], nothing overshoots).
//  4. Assemble on the cover and halve (each triangle is in the cover twice):
//        L_ij = sum over halfedges i->j of cot(angle opposite) / 4,   L_ii = -sum_j L_ij,
//        M_ii = sum over cover triangles at i of area / 6             (lumped mass)
//     For a clean manifold mesh whose triangles are already Delaunay this is the textbook
//     cotangent Laplacian L_ij = (cot alpha_ij + cot beta_ij) / 2 and barycentric mass.
//
// Shapes: positions n points; triangles 3 indices per triangle into positions, no index
// repeated within a triangle (drop those first); vertices no triangle uses get empty rows.
#pragma once
#include <Eigen/Sparse>
#include <glm/glm.hpp>

#include <cstdint>
#include <span>

namespace rs {

struct CotanLaplacian {
    Eigen::SparseMatrix<double> L;  // n x n, symmetric, negative semi-definite (libigl's sign):
                                    // (L u)_i = sum_j L_ij (u_j - u_i), every L_ij >= 0 for i != j
    Eigen::VectorXd mass;           // n, lumped area per vertex (0 for unused vertices)
    double mollify_delta = 0.0;     // the length added to every edge
    size_t flips = 0;               // intrinsic edge flips made
    size_t nonmanifold_edges = 0;   // edges with three or more triangles
    size_t boundary_edges = 0;      // edges with one triangle
};

CotanLaplacian cotan_laplacian(std::span<const glm::vec3> positions, std::span<const uint32_t> triangles);

}  // namespace rs
