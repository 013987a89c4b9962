// Euler orders, aim frames, swing-twist and transform blending (see rotation.h).
#include "core/rig/rotation.h"

#include <cmath>

namespace rs {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

// The axes of an order as (first applied, middle, last applied) indices 0 = X, 1 = Y, 2 = Z.
struct OrderAxes {
    int i, j, k;
};

OrderAxes order_axes(RotateOrder order) {
    switch (order) {
    case RotateOrder::XYZ: return {0, 1, 2};
    case RotateOrder::YZX: return {1, 2, 0};
    case RotateOrder::ZXY: return {2, 0, 1};
    case RotateOrder::XZY: return {0, 2, 1};
    case RotateOrder::YXZ: return {1, 0, 2};
    case RotateOrder::ZYX: return {2, 1, 0};
    }
    return {0, 1, 2};
}

glm::dvec3 unit_axis(int a) {
    glm::dvec3 e(0.0);
    e[a] = 1.0;
    return e;
}

// Row r, column c of a glm (column-major) matrix.
double at(const glm::dmat3& m, int r, int c) { return m[c][r]; }

// The angle equal to x modulo a whole turn that is nearest `near` (radians).
double nearest_turn(double x, double near) {
    return x + 2.0 * kPi * std::round((near - x) / (2.0 * kPi));
}

// Moves every angle of `e` to its copy nearest `prev`; returns the summed distance.
double align_to(glm::dvec3& e, const glm::dvec3& prev) {
    double cost = 0.0;
    for (int a = 0; a < 3; ++a) {
        e[a] = nearest_turn(e[a], prev[a]);
        cost += std::abs(e[a] - prev[a]);
    }
    return cost;
}

// The full triple for given first and middle angles: the last one is read from the residual
// R_k(gamma) = R * R_i(alpha)^T * R_j(beta)^T as a rotation about axis k. Reading gamma this
// way keeps the triple consistent with R even where alpha is ill-conditioned (near gimbal).
glm::dvec3 with_last_angle(const glm::dmat3& r, OrderAxes o, double alpha, double beta) {
    const glm::dmat3 ri = glm::mat3_cast(glm::angleAxis(alpha, unit_axis(o.i)));
    const glm::dmat3 rj = glm::mat3_cast(glm::angleAxis(beta, unit_axis(o.j)));
    const glm::dmat3 res = r * glm::transpose(ri) * glm::transpose(rj);
    const int m = (o.k + 1) % 3, n = (o.k + 2) % 3;  // about k: res(n,m) = sin, res(m,m) = cos
    glm::dvec3 e(0.0);
    e[o.i] = alpha;
    e[o.j] = beta;
    e[o.k] = std::atan2(at(res, n, m), at(res, m, m));
    return e;
}

}  // namespace

glm::quat euler_to_quat(glm::vec3 euler_deg, RotateOrder order) {
    const OrderAxes o = order_axes(order);
    const glm::vec3 rad = glm::radians(euler_deg);
    auto about = [&](int a) { return glm::angleAxis(rad[a], glm::vec3(unit_axis(a))); };
    return glm::normalize(about(o.k) * about(o.j) * about(o.i));
}

// R = R_k(gamma) R_j(beta) R_i(alpha), i applied first. With s = +1 for the cyclic orders
// (XYZ, YZX, ZXY) and -1 for the others, expanding the product gives
//   sin(beta) = -s R(k,i),  cos(beta) = hypot(R(k,j), R(k,k))          (beta in [-90, 90])
//   alpha = atan2(s R(k,j), R(k,k)),  gamma = atan2(s R(j,i), R(i,i)) (taken from the residual).
// The second solution is (alpha + pi, pi - beta, gamma + pi), since R_k(pi) R_j(pi) = R_i(pi)
// and R_i(pi) R_j(-beta) R_i(pi) = R_j(beta).
// Gimbal lock, cos(beta) < 1e-6: alpha keeps its previous value, gamma takes the rest.
glm::vec3 quat_to_euler(const glm::quat& q, RotateOrder order, glm::vec3 previous_deg) {
    glm::dquat dq(q.w, q.x, q.y, q.z);
    const double len = glm::length(dq);
    dq = len > 1e-30 && std::isfinite(len) ? dq / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
    const glm::dmat3 r = glm::mat3_cast(dq);
    const OrderAxes o = order_axes(order);
    const double s = o.j == (o.i + 1) % 3 ? 1.0 : -1.0;
    const glm::dvec3 prev = glm::dvec3(previous_deg) * kDegToRad;

    const double cos_beta = std::hypot(at(r, o.k, o.j), at(r, o.k, o.k));
    const double beta = std::atan2(-s * at(r, o.k, o.i), cos_beta);
    const bool gimbal = cos_beta < 1e-6;
    const double alpha = gimbal ? prev[o.i] : std::atan2(s * at(r, o.k, o.j), at(r, o.k, o.k));
    glm::dvec3 a = with_last_angle(r, o, alpha, beta);
    const double cost_a = align_to(a, prev);
    if (gimbal) return glm::vec3(a / kDegToRad);
    glm::dvec3 b = a;
    b[o.i] += kPi;
    b[o.j] = kPi - beta;
    b[o.k] += kPi;
    const double cost_b = align_to(b, prev);
    return glm::vec3((cost_a <= cost_b ? a : b) / kDegToRad);
}

glm::mat4 aim_frame(glm::vec3 origin, glm::vec3 aim_dir, glm::vec3 up_hint, float sign) {
    const double sg = sign < 0.0f ? -1.0 : 1.0;
    glm::dvec3 a(aim_dir);
    const double la = glm::length(a);
    a = la > 1e-12 && std::isfinite(la) ? a / la : glm::dvec3(1.0, 0.0, 0.0);

    glm::dvec3 up(up_hint);
    glm::dvec3 perp = up - glm::dot(up, a) * a;
    const double lu = glm::length(up);
    if (!(glm::length(perp) > 1e-6 * lu) || !(lu > 1e-12)) {
        // The world axis least aligned with the aim; X is taken as sign * X so that the
        // mirrored inputs choose the mirrored axis and the pair stays -M related.
        const glm::dvec3 m = glm::abs(a);
        up = glm::dvec3(0.0, 1.0, 0.0);
        if (m.z < m.y) up = glm::dvec3(0.0, 0.0, 1.0);
        if (m.x < glm::min(m.y, m.z)) up = glm::dvec3(sg, 0.0, 0.0);
        perp = up - glm::dot(up, a) * a;
    }
    const glm::dvec3 x = sg * a;
    const glm::dvec3 y = sg * glm::normalize(perp);
    const glm::dvec3 z = glm::cross(x, y);
    glm::mat4 f(1.0f);
    f[0] = glm::vec4(glm::vec3(x), 0.0f);
    f[1] = glm::vec4(glm::vec3(y), 0.0f);
    f[2] = glm::vec4(glm::vec3(z), 0.0f);
    f[3] = glm::vec4(origin, 1.0f);
    return f;
}

SwingTwist swing_twist(const glm::quat& q, glm::vec3 axis) {
    SwingTwist out;
    out.swing = q;
    const float ln = glm::length(axis);
    if (!(ln > 1e-20f)) return out;
    const glm::vec3 n = axis / ln;
    const float s = glm::dot(glm::vec3(q.x, q.y, q.z), n);  // sin(twist/2) * |q|
    const glm::quat t(q.w, s * n.x, s * n.y, s * n.z);
    const float lt = glm::length(t);
    if (!(lt > 1e-7f * glm::length(q))) return out;  // axis turned by 180 deg: twist undefined
    out.twist = t / lt;
    out.swing = q * glm::conjugate(out.twist);
    double deg = 2.0 * std::atan2(double(s), double(q.w)) / kDegToRad;  // (-360, 360]
    if (deg > 180.0) deg -= 360.0;
    if (deg <= -180.0) deg += 360.0;
    out.twist_deg = float(deg);
    return out;
}

RigidTransform to_rigid(const glm::mat4& m) {
    RigidTransform t;
    t.translation = glm::vec3(m[3]);
    glm::mat3 r(m);
    for (int c = 0; c < 3; ++c) {
        const float l = glm::length(r[c]);
        if (!(l > 1e-20f)) return t;  // a collapsed axis: keep the identity rotation
        r[c] /= l;
    }
    t.rotation = glm::normalize(glm::quat_cast(r));
    return t;
}

glm::mat4 to_mat4(const RigidTransform& t) {
    glm::mat4 m = glm::mat4_cast(t.rotation);
    m[3] = glm::vec4(t.translation, 1.0f);
    return m;
}

RigidTransform blend(const RigidTransform& a, const RigidTransform& b, float w) {
    w = w > 0.0f ? (w < 1.0f ? w : 1.0f) : 0.0f;  // also maps NaN to 0
    const glm::quat rb = glm::dot(a.rotation, b.rotation) < 0.0f ? -b.rotation : b.rotation;
    RigidTransform t;
    t.translation = glm::mix(a.translation, b.translation, w);
    t.rotation = glm::normalize(glm::slerp(a.rotation, rb, w));
    return t;
}

}  // namespace rs
