// Analytic two-bone rotate-plane IK (Maya's ikRPsolver) on joint POSITIONS, with the paper's
// stretchy limb (section 9.3) and elbow/knee lock (9.4). The rig derives the joints'
// orientations from the solved positions with aim frames (rotation.h).
//
// Per frame, no allocation. Never returns NaN for finite inputs, including the degenerate
// ones (target on the root, pole on the root-target line, zero-length bones or chains).
#pragma once
#include <glm/glm.hpp>

namespace rs {

struct TwoBoneIkInput {
    // Rest (or current FK) world positions of the chain: they give the bone lengths
    // A = |mid - root| (upper) and B = |end - mid| (lower); the chain's length is C = A + B.
    // The root stays where it is.
    glm::vec3 root{0.0f}, mid{0.0f}, end{0.0f};
    // World position the end should reach (the IK control). X = |target - root|.
    glm::vec3 target{0.0f};
    // Pole-vector control, world: the mid joint lies in the plane (root, target, pole), on the
    // pole's side of the root-target line.
    glm::vec3 pole{0.0f};
    // Stretchy limb (paper 9.3): while X <= C the bones keep their lengths (scale exactly 1);
    // beyond it both bones scale by X / C so that the end reaches the target.
    bool stretch = false;
    // Elbow/knee lock 0..1 (paper 9.4, the "choice" against stretch): blends the solved mid
    // towards the pole and the solved end towards the target; at 1 the mid sits exactly on the
    // pole and the bones take the lengths |pole - root| and |target - pole|. Clamped.
    float lock = 0.0f;
    // Fallback bend direction (unit, world) where the pole gives none: pole on the root-target
    // line, or target on the root. The rest mid's direction is the next fallback.
    glm::vec3 bend_hint{0.0f, 0.0f, 1.0f};
};

struct TwoBoneIkOutput {
    glm::vec3 mid{0.0f}, end{0.0f};  // solved world positions
    float upper_scale = 1.0f;        // |mid - root| / A (1 for a zero-length rest bone)
    float lower_scale = 1.0f;        // |end - mid| / B
    bool reached = false;            // the end is on the target
};

// The rotate-plane solve, in double precision (the triangle is ill-conditioned near full
// extension in float):
//   u = (target - root) / X, the aim; n = unit component of (pole - root) perpendicular to u.
//   s = X / C when stretching beyond C, else 1; a = s A, b = s B.
//   x = clamp(X, |a - b|, a + b): an unreachable target gives the straight (or fully folded)
//       chain aimed at it, end = root + x u.
//   Law of cosines at the root: cos(t) = (a^2 + x^2 - b^2) / (2 a x),
//   mid = root + a (cos(t) u + sin(t) n), sin(t) >= 0 so the mid is on the pole's side.
// Then lock l: mid = mix(mid, pole, l), end = mix(end, target, l).
// Degenerate inputs: C ~ 0 returns the rest positions (reached only if the target is on the
// end); X ~ 0 aims along the rest end (else the rest mid, else perpendicular to bend_hint).
TwoBoneIkOutput solve_two_bone_ik(const TwoBoneIkInput& in);

}  // namespace rs
