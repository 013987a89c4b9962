// Spline IK along a cubic Bezier curve by arc length (see spline_ik.h).
#include "core/rig/spline_ik.h"

#include <algorithm>
#include <cmath>

namespace rs {
namespace {

using glm::dvec3;

constexpr int kN = kArcLengthIntervals;

dvec3 point(const CubicBezier& c, double t) {
    const double u = 1.0 - t;
    return u * u * u * dvec3(c.p0) + 3.0 * u * u * t * dvec3(c.p1) + 3.0 * u * t * t * dvec3(c.p2) +
           t * t * t * dvec3(c.p3);
}

dvec3 derivative(const CubicBezier& c, double t) {
    const double u = 1.0 - t;
    return 3.0 * u * u * (dvec3(c.p1) - dvec3(c.p0)) + 6.0 * u * t * (dvec3(c.p2) - dvec3(c.p1)) +
           3.0 * t * t * (dvec3(c.p3) - dvec3(c.p2));
}

double speed(const CubicBezier& c, double t) { return glm::length(derivative(c, t)); }

// Integral of |B'| over [t0, t1] by 5-point Gauss-Legendre (exact for degree-9 polynomials).
double arc_length(const CubicBezier& c, double t0, double t1) {
    static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                    0.9061798459386640};
    static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                    0.2369268850561891, 0.2369268850561891};
    const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
    double sum = 0.0;
    for (int i = 0; i < 5; ++i) sum += w[i] * speed(c, mid + half * x[i]);
    return half * sum;
}

// A length scale of the control polygon, for "is this vector zero" tests.
double hull_size(const CubicBezier& c) {
    return glm::distance(dvec3(c.p0), dvec3(c.p1)) + glm::distance(dvec3(c.p1), dvec3(c.p2)) +
           glm::distance(dvec3(c.p2), dvec3(c.p3));
}

double param_at_length(const CubicBezier& c, const ArcLengthTable& table, double s) {
    s = std::clamp(s, 0.0, table.s[kN]);
    // First interval i whose end s[i+1] reaches s.
    const double* hi = std::lower_bound(table.s + 1, table.s + kN + 1, s);
    const int i = std::min(int(hi - table.s) - 1, kN - 1);
    const double t0 = double(i) / kN, t1 = double(i + 1) / kN;
    const double len = table.s[i + 1] - table.s[i];
    double t = len > 0.0 ? t0 + (t1 - t0) * (s - table.s[i]) / len : t0;
    // Newton on f(t) = s_i + L(t_i, t) - s, f' = |B'(t)| > 0 (f is increasing), kept in the bracket.
    // Quadratic convergence from the linear guess: stop once the arc-length error is below
    // 1e-7 of the interval (a few nanometres on a spine), usually after one or two steps.
    for (int it = 0; it < 4; ++it) {
        const double sp = speed(c, t);
        if (!(sp > 1e-12 * len * kN)) break;
        const double error = table.s[i] + arc_length(c, t0, t) - s;
        if (std::fabs(error) <= 1e-7 * len) break;
        t = std::clamp(t - error / sp, t0, t1);
    }
    return t;
}

}  // namespace

glm::vec3 bezier_point(const CubicBezier& c, float t) { return glm::vec3(point(c, t)); }

glm::vec3 bezier_derivative(const CubicBezier& c, float t) { return glm::vec3(derivative(c, t)); }

glm::vec3 bezier_tangent(const CubicBezier& c, float t) {
    const double tc = std::clamp(double(t), 0.0, 1.0);
    const double eps = 1e-9 * hull_size(c);
    dvec3 d = derivative(c, tc);
    if (!(glm::length(d) > eps)) d = point(c, std::min(tc + 1e-3, 1.0)) - point(c, std::max(tc - 1e-3, 0.0));
    if (!(glm::length(d) > 1e-3 * eps)) d = dvec3(c.p3) - dvec3(c.p0);
    if (!(glm::length(d) > 0.0)) return glm::vec3(0.0f, 1.0f, 0.0f);
    return glm::vec3(glm::normalize(d));
}

void build_arc_length_table(const CubicBezier& c, ArcLengthTable& table) {
    table.s[0] = 0.0;
    for (int i = 0; i < kN; ++i) table.s[i + 1] = table.s[i] + arc_length(c, double(i) / kN, double(i + 1) / kN);
}

float bezier_length(const CubicBezier& c) {
    ArcLengthTable table;
    build_arc_length_table(c, table);
    return float(table.s[kN]);
}

float bezier_param_at_length(const CubicBezier& c, const ArcLengthTable& table, float s) {
    return float(param_at_length(c, table, s));
}

SplineIkOutput solve_spline_ik(const SplineIkInput& in, std::span<glm::vec3> joints, std::span<float> params) {
    SplineIkOutput out;
    ArcLengthTable table;
    build_arc_length_table(in.curve, table);
    const double C = table.s[kN];
    if (!std::isfinite(C)) return out;
    out.curve_length = float(C);
    const double C0 = in.rest_curve_length;
    const double S = in.stretch && C0 > 0.0 && std::isfinite(C0) ? C / C0 : 1.0;
    out.stretch = float(S);
    out.joint_count = int(std::min(in.rest_lengths.size() + 1, joints.size()));

    const dvec3 end(in.curve.p3), end_tangent(bezier_tangent(in.curve, 1.0f));
    double rest_arc = 0.0;  // sum of the rest lengths before joint j
    for (int j = 0; j < out.joint_count; ++j) {
        if (j > 0) rest_arc += in.rest_lengths[j - 1];
        const double a = S * rest_arc;
        double t = 1.0;
        if (a <= C) {
            t = param_at_length(in.curve, table, a);
            joints[j] = glm::vec3(point(in.curve, t));
        } else {
            joints[j] = glm::vec3(end + (a - C) * end_tangent);
            out.overshoot = out.overshoot || a - C > 1e-6 * C;
        }
        if (size_t(j) < params.size()) params[j] = float(t);
    }
    return out;
}

}  // namespace rs
