// Weight painting brushes (no display: the app, the tests and the benchmark call the same
// code). A dab is one application of a brush at one place; a stroke is a run of dabs.
//
// Every brush moves weights toward a target by `strength * falloff(d / radius)`, d the
// distance in rest space from the dab's centre (so a stroke paints the same flesh in any pose):
//   add       w + s f             subtract  w - s f
//   replace   w + (value - w) s f (value in 0..1)
//   smooth    w + (mean - w) s f  (mean: the joint's weight over the vertex's neighbours
//                                  along the surface, read before the dab)
//   blur      the same on every joint's weight at once (smooth across joints)
// then settle_influences (core/skin/paint_vertex.h) keeps the vertex valid: no negatives, a
// sum of 1, at most `slots` influences, locked joints untouched and the others taking up the
// difference. With X-mirror a second dab at the centre's mirror image (x -> -x) paints the
// joint's mirror twin (mirror_bones, as the automatic weights pair them), so on a symmetric
// mesh the mirrored vertex gets the mirrored joint's same value; where the two dabs overlap
// (near x = 0) a vertex takes both targets at once, symmetrically.
#pragma once
#include "core/skin/paint_surface.h"
#include "core/skin/paint_vertex.h"

#include <optional>
#include <vector>

namespace rs {

enum class BrushTool { Add, Subtract, Replace, Smooth, Blur };
enum class Falloff { Smooth, Linear, Constant };

struct Brush {
    BrushTool tool = BrushTool::Add;
    float radius = 0.05f;     // in rest-space metres (the app converts screen pixels)
    float strength = 0.5f;    // 0..1 per dab
    float value = 1.0f;       // replace's target weight
    Falloff falloff = Falloff::Smooth;
    bool x_mirror = false;
};

// 1 at the centre, 0 at and past t = 1. Smooth: 1 - 3t^2 + 2t^3 (flat at both ends).
float brush_falloff(Falloff falloff, float t);

struct Dab {
    glm::vec3 centre{0.0f};   // rest space
    int joint = -1;           // bone index (= joint index); any value for blur
    // Front faces only: the view direction (into the screen) and per original vertex the
    // normals the user sees; a vertex whose normal does not face the viewer is left alone.
    // Empty normals: through the mesh. The mirrored dab is not tested (its side is unseen).
    std::optional<glm::vec3> view;
    const std::vector<glm::vec3>* normals = nullptr;
};

// Applies brushes to weights on one surface. Holds scratch space so a dab allocates nothing
// once warm. `bone_mirror` (mirror_bones) is needed only for X-mirror; a bone without twin
// mirrors to itself.
class WeightPainter {
public:
    explicit WeightPainter(PaintSurface surface) : surface_(std::move(surface)) {}
    const PaintSurface& surface() const { return surface_; }

    // Paints `weights` (original vertex order) and returns the original vertices it changed
    // (valid until the next call).
    const std::vector<int>& dab(SkinWeights& weights, const Brush& brush, const Dab& dab, const PaintLocks& locks,
                                const std::vector<int>& bone_mirror = {});

private:
    struct Target {
        int welded;
        Influences next;
    };
    void gather(const Brush& brush, const Dab& dab, const glm::vec3& centre, bool test_facing, std::vector<float>& falloff);
    Influences target(const SkinWeights& weights, const Brush& brush, int welded, int joint, float f, int mirror_joint,
                      float mirror_f) const;
    float neighbour_mean(const SkinWeights& weights, int welded, int joint) const;

    PaintSurface surface_;
    std::vector<float> falloff_, mirror_falloff_;  // per welded vertex, 0 outside
    std::vector<int> hit_;                         // welded vertices under either dab
    std::vector<Target> targets_;
    std::vector<int> changed_;
};

}  // namespace rs
