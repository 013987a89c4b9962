// Whole-mesh weight commands of the Paint Weights mode. Each keeps every vertex valid the way
// a brush does (settle_influences: sum 1, at most `slots` influences, locked joints kept).
#pragma once
#include "core/skin/paint_surface.h"
#include "core/skin/paint_vertex.h"

#include <vector>

namespace rs {

// `iterations` Jacobi steps of w_j <- w_j + strength (mean of the neighbours' w_j - w_j) on
// every vertex, joint j only (the others take up the difference). Returns the vertices changed.
size_t smooth_joint_weights(SkinWeights& weights, const PaintSurface& surface, int joint, int iterations, float strength,
                            const PaintLocks& locks);

// Drops every unlocked influence below `threshold` (the vertex's largest always stays) and
// renormalises. Returns the vertices changed.
size_t prune_weights_below(SkinWeights& weights, float threshold, const PaintLocks& locks);

// Copies the weights of the side x > 0 (`from_positive`) or x < 0 onto its mirror image, each
// joint mapped to its twin (`bone_mirror`, mirror_bones; a joint without twin maps to itself).
// Vertices on the plane are averaged with their own image. Vertices without an image (an
// asymmetric mesh) keep theirs and are counted in `unmatched`. Returns the vertices changed.
size_t mirror_weights_side(SkinWeights& weights, const PaintSurface& surface, const std::vector<int>& bone_mirror,
                           bool from_positive, const PaintLocks& locks, size_t* unmatched = nullptr);

// Re-heat: blends the automatic weights of the joints `group` (a joint and the joints around
// it) back into the painted ones by `blend` (0..1). Per vertex where either gives the group
// weight, the target keeps the painted weights of the other joints, scaled to leave the group
// exactly its automatic share, and the vertex moves toward it by `blend`. Returns the vertices changed.
size_t blend_automatic_weights(SkinWeights& weights, const SkinWeights& automatic, const std::vector<int>& group, float blend,
                               const PaintLocks& locks);

}  // namespace rs
