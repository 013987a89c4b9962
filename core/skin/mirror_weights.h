// Symmetry by construction: on a mirror-symmetric mesh with a mirror-symmetric skeleton
// (mirror plane x = 0, the frame's convention), the weights of a vertex and of its mirror
// image are made mirror images of each other.
#pragma once
#include "core/skin/skin_weights.h"

#include <glm/glm.hpp>

#include <span>
#include <utility>
#include <vector>

namespace rs {

// For each point its mirror image (x -> -x) among the points, within `tolerance`, or -1.
// A point on the plane is its own image.
std::vector<int> mirror_points(std::span<const glm::vec3> points, float tolerance);

// For each bone its mirror twin (head and tail mirrored within `tolerance`, same deform
// flag), or -1. A bone on the plane is its own twin.
std::vector<int> mirror_bones(const std::vector<Bone>& bones, float tolerance);

// Averages each vertex's (bone, weight) list with its mirror vertex's, bones mapped to their
// twins: w'(v) = (w(v) + M w(m(v))) / 2. Vertices without an image keep theirs. Needs every
// bone appearing in a list to have a twin (mirror_bones); returns false and changes nothing
// otherwise. Vertices are split over `threads` threads.
bool symmetrize_weights(std::vector<std::vector<std::pair<int, float>>>& dense, const std::vector<int>& vertex_mirror,
                        const std::vector<int>& bone_mirror, int threads = 1);

}  // namespace rs
