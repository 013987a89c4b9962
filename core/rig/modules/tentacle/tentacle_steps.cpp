#include "core/rig/modules/tentacle/tentacle_steps.h"

#include "core/rig/rotation.h"
#include "core/rig/spline_ik.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace rs {

namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 origin_of(const glm::mat4& m) { return glm::vec3(m[3]); }

float attribute(const RigPose& pose, int index, float fallback) { return index >= 0 ? pose.attributes[size_t(index)] : fallback; }

// The curve before the mid control's offset.
CubicBezier end_curve(const glm::mat4& base, const glm::mat4& tip, float tangent, float sign) {
    const glm::vec3 p0 = origin_of(base), p3 = origin_of(tip);
    const float handle = tangent * glm::length(p3 - p0);
    return {p0, p0 + sign * glm::normalize(glm::vec3(base[0])) * handle, p3 - sign * glm::normalize(glm::vec3(tip[0])) * handle, p3};
}

// The first curve point after parameter t0 at distance `length` from `from`, or false when the
// curve ends nearer. Marches the parameter, then bisects the crossing (in double).
bool walk(const CubicBezier& c, const glm::vec3& from, float length, float& t0, glm::vec3& out) {
    constexpr int kSteps = 64;
    const double target = double(length);
    auto dist = [&](double t) { return double(glm::length(bezier_point(c, float(t)) - from)); };
    double lo = t0;
    for (int k = 1; k <= kSteps; ++k) {
        double hi = std::min(1.0, double(t0) + double(k) / kSteps);
        if (dist(hi) >= target) {
            for (int it = 0; it < 40; ++it) {
                const double mid = 0.5 * (lo + hi);
                (dist(mid) < target ? lo : hi) = mid;
            }
            t0 = float(hi);
            // Exactly `length` from `from`, along the direction of the crossing point.
            const glm::vec3 d = bezier_point(c, t0) - from;
            out = from + d * (length / std::max(glm::length(d), 1e-30f));
            return true;
        }
        lo = hi;
        if (hi >= 1.0) break;
    }
    return false;
}

}  // namespace

glm::mat4 tentacle_anchor(const glm::mat4& base, const glm::mat4& tip, float tangent, float sign) {
    const glm::quat q = glm::slerp(glm::quat_cast(glm::mat3(base)), glm::quat_cast(glm::mat3(tip)), 0.5f);
    glm::mat4 m = glm::mat4_cast(q);
    m[3] = glm::vec4(bezier_point(end_curve(base, tip, tangent, sign), 0.5f), 1.0f);
    return m;
}

void tentacle_anchor_step(const CustomStep& step, const Rig& rig, const RigPose&, RigState& s) {
    const std::span<const int> p = step_ints(rig, step);
    const std::span<const float> f = step_floats(rig, step);
    s.world[size_t(p[2])] = tentacle_anchor(s.world[size_t(p[0])], s.world[size_t(p[1])], f[0], f[1]);
}

void tentacle_curve_step(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& s) {
    const std::span<const int> p = step_ints(rig, step);
    const std::span<const float> f = step_floats(rig, step);
    const glm::mat4& base = s.world[size_t(p[0])];
    const glm::mat4& tip = s.world[size_t(p[1])];
    const int n = p[5];
    const std::span<const int> nodes = p.subspan(6, size_t(n));
    const float tangent = f[0], sign = f[1], c0 = f[2];
    const std::span<const float> arc = f.subspan(3, size_t(n)), lengths = f.subspan(3 + size_t(n), size_t(n - 1));

    CubicBezier c = end_curve(base, tip, tangent, sign);
    const glm::vec3 shift = (4.0f / 3.0f) * (origin_of(s.world[size_t(p[3])]) - origin_of(s.world[size_t(p[2])]));
    c.p1 += shift;
    c.p2 += shift;

    // Positions first, into the nodes' translations.
    const bool stretch = attribute(pose, p[4], 1.0f) > 0.5f;
    if (stretch) {
        ArcLengthTable table;
        build_arc_length_table(c, table);
        const float scale = c0 > 0.0f ? float(table.s[kArcLengthIntervals]) / c0 : 1.0f;
        for (int i = 0; i < n; ++i) {
            const glm::vec3 at = i == 0 ? c.p0 : i == n - 1 ? c.p3 : bezier_point(c, bezier_param_at_length(c, table, arc[size_t(i)] * scale));
            s.world[size_t(nodes[size_t(i)])][3] = glm::vec4(at, 1.0f);
        }
    } else {
        float t = 0.0f;
        bool on_curve = true;
        const glm::vec3 end_dir = bezier_tangent(c, 1.0f);
        glm::vec3 at = c.p0;
        s.world[size_t(nodes[0])][3] = glm::vec4(at, 1.0f);
        for (int i = 1; i < n; ++i) {
            const float len = lengths[size_t(i - 1)];
            glm::vec3 next;
            on_curve = on_curve && walk(c, at, len, t, next);
            if (!on_curve) next = at + end_dir * len;  // past the curve's end: straight on
            at = next;
            s.world[size_t(nodes[size_t(i)])][3] = glm::vec4(at, 1.0f);
        }
    }

    // Frames: X along each segment, Z blended from the base's to the tip's by rest arc length.
    const glm::quat qa = glm::quat_cast(glm::mat3(base)), qb = glm::quat_cast(glm::mat3(tip));
    for (int i = 0; i < n; ++i) {
        glm::mat4& m = s.world[size_t(nodes[size_t(i)])];
        const glm::vec3 at = origin_of(m);
        if (i == n - 1) {
            m = glm::mat4(glm::mat3(tip));
            m[3] = glm::vec4(at, 1.0f);
            break;
        }
        const glm::vec3 aim = origin_of(s.world[size_t(nodes[size_t(i + 1)])]) - at;
        const float u = c0 > 0.0f ? arc[size_t(i)] / c0 : 0.0f;
        const glm::vec3 z = glm::slerp(qa, qb, u) * glm::vec3(0, 0, 1);
        m = aim_frame(at, aim, glm::cross(z, aim), sign);
    }
}

void tentacle_overlay_step(const CustomStep& step, const Rig& rig, const RigPose& pose, RigState& s) {
    const std::span<const int> p = step_ints(rig, step);
    const int n = p[3];
    const std::span<const int> in = p.subspan(4, size_t(n)), out = p.subspan(4 + size_t(n), size_t(n));
    const float curl = attribute(pose, p[0], 0.0f), wave = attribute(pose, p[1], 0.0f);
    // fmod is exact, so a phase and the phase plus whole turns give the same bits.
    const float phase = glm::radians(std::fmod(attribute(pose, p[2], 0.0f), 360.0f));
    const int bones = n - 1;
    auto bone_angle = [&](int k) {
        return k < 0 ? 0.0f : wave * std::cos(2.0f * kPi * (float(k) + 0.5f) / float(bones) + phase);
    };
    bool turned = false;  // until a joint turns, the outputs are the inputs
    for (int k = 0; k < n; ++k) {
        const glm::mat4& blended = s.world[size_t(in[size_t(k)])];
        const float bend_z = k < bones ? curl / float(bones) : 0.0f;
        const float bend_y = k < bones ? bone_angle(k) - bone_angle(k - 1) : 0.0f;
        if (!turned && bend_z == 0.0f && bend_y == 0.0f) {
            s.world[size_t(out[size_t(k)])] = blended;
            continue;
        }
        glm::mat4 m = blended;
        if (turned) {  // the parent output times the blended chain's local transform
            const glm::mat4& parent_in = s.world[size_t(in[size_t(k - 1)])];
            m = s.world[size_t(out[size_t(k - 1)])] * (glm::inverse(parent_in) * blended);
        }
        // Y (the wave) then Z (the curl), in the joint's own frame, as DrivenStep composes them.
        m = m * glm::mat4_cast(euler_to_quat(glm::vec3(0.0f, bend_y, bend_z), RotateOrder::YXZ));
        s.world[size_t(out[size_t(k)])] = m;
        turned = true;
    }
}

}  // namespace rs
