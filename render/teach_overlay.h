// The teaching view's overlays (issue #14) as lines drawn over everything: the two-bone IK
// triangle with its reach and pole plane, the spline with its control points and joints, each
// driven curve plotted beside its control with the current value marked, and the two candidate
// transforms of a blend or space switch drawn faintly. The same lines serve the viewport and
// `rigstudio render --explain`.
#pragma once
#include "core/teach/explain.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

#include <vector>

namespace rs {

// The overlay's colours (tests look for them in the picture).
inline constexpr glm::vec4 kTeachBoneColor{0.0f, 0.95f, 1.0f, 1.0f};      // A and B, and the spline's joints
inline constexpr glm::vec4 kTeachReachColor{0.55f, 0.85f, 1.0f, 1.0f};    // X, the root to the target
inline constexpr glm::vec4 kTeachStretchColor{1.0f, 0.55f, 0.0f, 1.0f};   // X beyond C, the lock's pull
inline constexpr glm::vec4 kTeachPoleColor{1.0f, 0.2f, 1.0f, 1.0f};       // the pole vector and plane
inline constexpr glm::vec4 kTeachCurveColor{0.3f, 1.0f, 0.3f, 1.0f};      // the spline, the driven curves
inline constexpr glm::vec4 kTeachMarkColor{1.0f, 1.0f, 0.2f, 1.0f};       // current values, driven joints
inline constexpr glm::vec4 kTeachFaintColor{0.75f, 0.75f, 0.8f, 0.45f};   // candidates, plot axes

// Appends the explanation's overlay. `camera` orients the driven-curve plots to face the view
// and, with the viewport's `height` in pixels, sets the lines' width; `size` is the plots'
// width in metres (a fifth of the character's height reads with the whole character in view).
void teach_overlay_lines(const Rig& rig, const RigState& state, const Explanation& e, const Camera& camera, int height,
                         float size, std::vector<OverlayLine>& out);

}  // namespace rs
