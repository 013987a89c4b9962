// Spline IK for the spine and the neck (paper 7, 7.3 and 8): a cubic Bezier curve from the hips
// (or neck base) control to the chest (or head) control, the chain's joints distributed along
// it by arc length, optionally stretching with the curve by S = C / C0.
//
// Per frame, no allocation: the arc-length table lives on the stack, the joints are written
// into the caller's array.
#pragma once
#include <glm/glm.hpp>

#include <span>

namespace rs {

// B(t) = (1-t)^3 p0 + 3 (1-t)^2 t p1 + 3 (1-t) t^2 p2 + t^3 p3,  t in [0, 1].
struct CubicBezier {
    glm::vec3 p0{0.0f};  // curve start: the hips (spine) or the neck base, world
    glm::vec3 p1{0.0f};  // start handle: p0 + the start control's aim axis * handle length
    glm::vec3 p2{0.0f};  // end handle: p3 - the end control's aim axis * handle length
    glm::vec3 p3{0.0f};  // curve end: the chest (spine) or the head, world
};

glm::vec3 bezier_point(const CubicBezier& c, float t);
// B'(t) = 3 (1-t)^2 (p1 - p0) + 6 (1-t) t (p2 - p1) + 3 t^2 (p3 - p2)  (not normalized).
glm::vec3 bezier_derivative(const CubicBezier& c, float t);
// The unit tangent at parameter t (clamped to [0, 1]), for aiming a joint along the curve.
// Where B'(t) vanishes (a handle on its end point) the central difference of B over
// t +- 1e-3 is used, then p3 - p0, then world +Y.
glm::vec3 bezier_tangent(const CubicBezier& c, float t);

// Cumulative arc length s[i] = length of B over [0, i / N], N = kArcLengthIntervals, each
// interval integrated by 5-point Gauss-Legendre quadrature of |B'(t)| (about 1e-7 relative
// for spine-like curves). 13 doubles: meant to sit on the stack.
constexpr int kArcLengthIntervals = 12;
struct ArcLengthTable {
    double s[kArcLengthIntervals + 1];
};
void build_arc_length_table(const CubicBezier& c, ArcLengthTable& table);

// The curve length C (as build_arc_length_table's last entry). The rig measures the rest
// curve with it once at build time: C0.
float bezier_length(const CubicBezier& c);

// The parameter t where the arc length from p0 is `s` (clamped to [0, C]): the table brackets
// t within 1/N, then Newton steps on L(t) - s with L'(t) = |B'(t)| refine it.
float bezier_param_at_length(const CubicBezier& c, const ArcLengthTable& table, float s);

struct SplineIkInput {
    CubicBezier curve;
    // rest_lengths[i]: rest length of the segment from joint i to joint i+1, measured along the
    // rest curve. Joint 0 sits on p0; the chain has rest_lengths.size() + 1 joints.
    std::span<const float> rest_lengths;
    // C0: the rest curve's length (bezier_length of the rest curve). <= 0 disables stretch.
    float rest_curve_length = 0.0f;
    // On: every segment scales by S = C / C0, so a chain built along the rest curve spans the
    // posed curve exactly (paper 7.3). Off: the joints keep their rest arc lengths; a chain
    // longer than the curve continues past p3 along the end tangent in a straight line.
    bool stretch = false;
};

struct SplineIkOutput {
    float stretch = 1.0f;       // S = C / C0 when stretching, else exactly 1
    float curve_length = 0.0f;  // C, the posed curve's length
    int joint_count = 0;        // joints written: min(rest_lengths.size() + 1, joints.size()); 0 for a non-finite curve
    bool overshoot = false;     // some joints lie past p3 on the extrapolated tangent
};

// Joint j goes to arc length a_j = S * sum_{i<j} rest_lengths[i] from p0:
//   a_j <= C:  joints[j] = B(t_j) with t_j = bezier_param_at_length(a_j);
//   a_j >  C:  joints[j] = p3 + (a_j - C) * bezier_tangent(1), t_j = 1.
// `params` (optional, may be empty) receives t_j for the joints it has room for: aim joints
// with bezier_tangent(curve, t_j).
SplineIkOutput solve_spline_ik(const SplineIkInput& in, std::span<glm::vec3> joints, std::span<float> params = {});

}  // namespace rs
