// Analytic two-bone rotate-plane IK with stretch and lock (see two_bone_ik.h for the math).
#include "core/rig/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace rs {
namespace {

using glm::dvec3;

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// v / |v| into `out` when |v| > eps (and finite); false otherwise.
bool normalized(const dvec3& v, double eps, dvec3& out) {
    const double l = glm::length(v);
    if (!(l > eps) || !std::isfinite(l)) return false;
    out = v / l;
    return true;
}

// The component of v perpendicular to the unit u.
dvec3 perpendicular(const dvec3& v, const dvec3& u) { return v - glm::dot(v, u) * u; }

// A unit vector perpendicular to v (the world axis least aligned with v, made perpendicular);
// +X when v is zero.
dvec3 any_perpendicular(const dvec3& v) {
    dvec3 u;
    if (!normalized(v, 1e-30, u)) return dvec3(1.0, 0.0, 0.0);
    const dvec3 m = glm::abs(u);
    dvec3 e(0.0, 1.0, 0.0);
    if (m.z < m.y) e = dvec3(0.0, 0.0, 1.0);
    if (m.x < std::min(m.y, m.z)) e = dvec3(1.0, 0.0, 0.0);
    return glm::normalize(perpendicular(e, u));
}

// The aim u from the root: towards the target; when the target sits on the root, along the
// rest end, else the rest mid, else any direction perpendicular to bend_hint.
dvec3 aim_direction(const dvec3& root, const dvec3& target, const TwoBoneIkInput& in, double eps) {
    dvec3 u;
    if (normalized(target - root, eps, u)) return u;
    if (normalized(dvec3(in.end) - root, eps, u)) return u;
    if (normalized(dvec3(in.mid) - root, eps, u)) return u;
    return any_perpendicular(finite(in.bend_hint) ? dvec3(in.bend_hint) : dvec3(0.0));
}

// The bend direction n (unit, perpendicular to u): the pole's side, else bend_hint's, else
// the rest mid's, else any perpendicular.
dvec3 bend_direction(const dvec3& root, const dvec3& u, const TwoBoneIkInput& in, bool use_pole, double eps) {
    dvec3 n;
    if (use_pole && normalized(perpendicular(dvec3(in.pole) - root, u), eps, n)) return n;
    if (finite(in.bend_hint) && normalized(perpendicular(dvec3(in.bend_hint), u), 1e-6, n)) return n;
    if (normalized(perpendicular(dvec3(in.mid) - root, u), eps, n)) return n;
    return any_perpendicular(u);
}

// cos and sin of the angle at the root of the triangle with sides a (upper), b (lower) and x
// (root to end), x already clamped into [|a - b|, a + b]. Law of cosines:
//   b^2 = a^2 + x^2 - 2 a x cos(t)  =>  cos(t) = (a^2 + x^2 - b^2) / (2 a x),  sin(t) >= 0.
// At the bounds the chain is straight (cos 1) or folded (cos +-1); a fold onto the root
// (a == b within 1e-7 of the chain, x ~ 0) takes the limit t = 90 deg, out along n.
void root_angle(double a, double b, double x, double& c, double& s) {
    s = 0.0;
    if (x >= a + b) {
        c = 1.0;
    } else if (x <= 1e-7 * (a + b)) {
        c = 0.0, s = 1.0;
    } else if (x <= std::abs(a - b)) {
        c = a >= b ? 1.0 : -1.0;
    } else {
        c = std::clamp((a * a + x * x - b * b) / (2.0 * a * x), -1.0, 1.0);
        s = std::sqrt(1.0 - c * c);
    }
}

float safe_ratio(double len, double rest) { return rest > 1e-30 ? float(len / rest) : 1.0f; }

}  // namespace

TwoBoneIkOutput solve_two_bone_ik(const TwoBoneIkInput& in) {
    TwoBoneIkOutput out;
    if (!finite(in.root) || !finite(in.mid) || !finite(in.end)) return out;  // nothing sane to keep
    out.mid = in.mid, out.end = in.end;
    if (!finite(in.target)) return out;
    const bool has_pole = finite(in.pole);
    const float lock = has_pole && in.lock > 0.0f ? std::min(in.lock, 1.0f) : 0.0f;

    const dvec3 root(in.root), target(in.target);
    const double A = glm::distance(dvec3(in.mid), root), B = glm::distance(dvec3(in.end), dvec3(in.mid));
    const double C = A + B, X = glm::distance(target, root);
    double s = 1.0;
    if (C > 1e-30) {
        const double eps = 1e-6 * C;  // below this a direction is noise
        const dvec3 u = aim_direction(root, target, in, eps);
        const dvec3 n = bend_direction(root, u, in, has_pole, eps);
        if (in.stretch && X > C) s = X / C;
        const double a = s * A, b = s * B;
        const double x = std::clamp(X, std::abs(a - b), a + b);
        double c, sn;
        root_angle(a, b, x, c, sn);
        out.mid = glm::vec3(root + a * (c * u + sn * n));
        out.end = glm::vec3(root + x * u);
        const double tol = 1e-7 * C;  // as root_angle's fold: float noise in A, B
        out.reached = X <= a + b + tol && X >= std::abs(a - b) - tol;
    } else {
        out.reached = glm::distance(in.target, in.end) <= 1e-30f;
    }
    out.upper_scale = out.lower_scale = float(s);
    if (lock > 0.0f) {
        out.mid = glm::mix(out.mid, in.pole, lock);
        out.end = glm::mix(out.end, in.target, lock);
        out.upper_scale = safe_ratio(glm::distance(dvec3(out.mid), root), A);
        out.lower_scale = safe_ratio(glm::distance(dvec3(out.end), dvec3(out.mid)), B);
        out.reached = out.reached || lock >= 1.0f;
    }
    return out;
}

}  // namespace rs
