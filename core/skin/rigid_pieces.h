// Separate pieces that move as one. Meshes are often made of parts (a robot's plates, eyes,
// teeth, a helmet, buckles) that an artist binds whole to one bone; the heat blends each near
// a joint like flesh. After the solve, a piece that gives at least `share` of its weight to one
// bone is bound wholly to that bone. A part that spans a joint (a sleeve over the elbow, a
// body in one piece) shares its weight more evenly and stays blended.
#pragma once
#include "core/mesh/vertex_weights.h"

#include <span>
#include <vector>

namespace rs {

struct RigidPiece {
    int piece = -1;
    int bone = -1;       // the bone it now moves with
    float share = 0.0f;  // of the piece's weight the heat gave that bone
};

// piece_of_vertex: per vertex of `weights`, its piece in [0, piece_count), or -1 (left alone).
// A piece's weight per bone is summed over its vertices. share <= 0 changes nothing.
std::vector<RigidPiece> make_pieces_rigid(SkinWeights& weights, std::span<const int> piece_of_vertex, int piece_count, float share);

}  // namespace rs
