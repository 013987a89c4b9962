// Rig evaluation: one pass over the precomputed steps, each reading and writing world matrices
// in RigState. No allocation and no look-ups by name happen here.
#include "core/rig/evaluate.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <cmath>
#include <span>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace rs {

namespace {

glm::vec3 origin_of(const glm::mat4& m) { return glm::vec3(m[3]); }

// a * b for the rig's affine matrices: each result column is a weighted sum of a's columns.
// This is the evaluation's inner loop, so it uses SSE (x86-64's baseline) four floats at a
// time where available; the scalar fallback skips a's last row, which is always 0 0 0 1.
glm::mat4 affine_mul(const glm::mat4& a, const glm::mat4& b) {
    glm::mat4 r;
#if defined(__SSE2__)
    const __m128 a0 = _mm_loadu_ps(&a[0][0]), a1 = _mm_loadu_ps(&a[1][0]), a2 = _mm_loadu_ps(&a[2][0]), a3 = _mm_loadu_ps(&a[3][0]);
    for (int c = 0; c < 4; ++c) {
        __m128 v = _mm_mul_ps(a0, _mm_set1_ps(b[c][0]));
        v = _mm_add_ps(v, _mm_mul_ps(a1, _mm_set1_ps(b[c][1])));
        v = _mm_add_ps(v, _mm_mul_ps(a2, _mm_set1_ps(b[c][2])));
        v = _mm_add_ps(v, _mm_mul_ps(a3, _mm_set1_ps(b[c][3])));
        _mm_storeu_ps(&r[c][0], v);
    }
#else
    for (int c = 0; c < 4; ++c) {
        for (int k = 0; k < 3; ++k) r[c][k] = a[0][k] * b[c][0] + a[1][k] * b[c][1] + a[2][k] * b[c][2] + a[3][k] * b[c][3];
        r[c][3] = b[c][3];
    }
#endif
    return r;
}

// The rotation matrix of Euler angles in a rotation order, built directly from the three
// elementary rotations (the same as mat3_cast(euler_to_quat), with fewer operations).
glm::mat3 euler_matrix(const glm::vec3& deg, RotateOrder order) {
    static constexpr int kAxes[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
    const int* axes = kAxes[int(order)];  // applied first to last
    glm::mat3 r(1.0f);
    for (int k = 0; k < 3; ++k) {
        const int a = axes[k];
        if (deg[a] == 0.0f) continue;
        const float rad = glm::radians(deg[a]), c = std::cos(rad), s = std::sin(rad);
        const int i = (a + 1) % 3, j = (a + 2) % 3;  // the plane the axis turns
        // r = R_a * r: only rows i and j change (later rotations apply about the fixed axes).
        for (int col = 0; col < 3; ++col) {
            const float vi = r[col][i], vj = r[col][j];
            r[col][i] = c * vi - s * vj;
            r[col][j] = s * vi + c * vj;
        }
    }
    return r;
}

glm::mat4 channel_matrix(const RigControl& c, const ControlChannels& ch) {
    glm::mat4 m = ch.rotate == glm::vec3(0.0f) ? glm::mat4(1.0f) : glm::mat4(euler_matrix(ch.rotate, c.order));
    m[3] = glm::vec4(ch.translate, 1.0f);
    return m;
}

glm::mat4 parent_world(const Rig& rig, const RigState& s, int node) {
    const int p = rig.nodes[node].parent;
    return p >= 0 ? s.world[p] : glm::mat4(1.0f);
}

// The node's own motion: its control's channels, then any driven rotation. Skips the work
// for nodes that have neither (helpers, tips), which are most of them.
glm::mat4 local_motion(const Rig& rig, const RigPose& pose, const RigState& s, int node) {
    const int c = rig.nodes[node].control;
    const glm::vec3& d = s.driven[node];
    const bool driven = d != glm::vec3(0.0f);
    const glm::mat4 turn = driven ? glm::mat4(euler_matrix(d, RotateOrder::YXZ)) : glm::mat4(1.0f);
    if (c < 0) return turn;
    const glm::mat4 channels = channel_matrix(rig.controls[c], pose.channels[c]);
    return driven ? affine_mul(channels, turn) : channels;
}

// Inverse of a rigid transform (rotation and translation): transpose the rotation.
glm::mat4 rigid_inverse(const glm::mat4& m) {
    const glm::mat3 rt = glm::transpose(glm::mat3(m));
    glm::mat4 r(rt);
    r[3] = glm::vec4(-(rt * glm::vec3(m[3])), 1.0f);
    return r;
}

float attribute(const RigPose& pose, int index, float fallback) { return index >= 0 ? pose.attributes[index] : fallback; }

bool muted(const EvaluateOptions& o, int attribute) {
    return attribute >= 0 && size_t(attribute) < o.muted_attributes.size() && o.muted_attributes[size_t(attribute)] != 0;
}

struct StepRunner {
    const Rig& rig;
    const RigPose& pose;
    RigState& s;
    const EvaluateOptions& options;

    void operator()(const FkStep& st) const {
        const RigNode& node = rig.nodes[st.node];
        if (node.control < 0 && s.driven[st.node] == glm::vec3(0.0f)) {  // a helper or tip: parent * offset
            s.world[st.node] = affine_mul(parent_world(rig, s, st.node), node.offset);
            return;
        }
        glm::mat4 motion = local_motion(rig, pose, s, st.node);
        if (st.pivot >= 0) {
            const glm::vec3 p = pose.channels[st.pivot].translate;
            const glm::vec3 t(motion[3]);
            motion[3] = glm::vec4(0, 0, 0, 1);
            motion = glm::translate(glm::mat4(1.0f), t + p) * motion * glm::translate(glm::mat4(1.0f), -p);
        }
        s.world[st.node] = affine_mul(affine_mul(parent_world(rig, s, st.node), rig.nodes[st.node].offset), motion);
    }

    void operator()(const DrivenStep& st) const {
        if (!options.muted_attributes.empty() && muted(options, st.attribute)) return;
        s.driven[st.node][st.axis] += evaluate(st.curve, pose.attributes[st.attribute]);
    }

    void operator()(const TwoBoneIkStep& st) const {
        spring_target(rig, pose, s, st);
        const TwoBoneIkInput in = two_bone_ik_input(rig, pose, s, st, options);
        const TwoBoneIkOutput out = solve_two_bone_ik(in);
        // Frames: X along each bone, Y towards the fold: for the upper bone the side the end
        // lies on, for the lower the side the root lies on. (The mid's offset from the
        // root-end line, projected off each bone, flips sign once the angle at the root or
        // at the end passes 90 deg, which twisted a deeply folded thigh by 180 deg.)
        const glm::vec3 upper = out.mid - in.root, lower = out.end - out.mid;
        const glm::vec3 across = glm::cross(upper, lower);  // the fold plane's normal
        const float len2 = std::max(glm::dot(upper, upper) * glm::dot(lower, lower), 1e-30f);
        glm::vec3 upper_fold = lower, lower_fold = -upper;
        // Straight within 1e-4 rad (float noise would pick the side): away from the pole, the
        // side the solved triangle folds to as it straightens.
        if (glm::dot(across, across) < 1e-8f * len2) upper_fold = lower_fold = in.root - in.pole;
        s.world[st.upper] = aim_frame(in.root, upper, upper_fold, st.sign);
        s.world[st.lower] = aim_frame(out.mid, lower, lower_fold, st.sign);
        glm::mat4 end = s.world[st.target] * st.end_offset;
        end[3] = glm::vec4(out.end, 1.0f);
        s.world[st.end] = end;
    }

    void operator()(const BlendStep& st) const {
        const float w = std::clamp(attribute(pose, st.attribute, 0.0f) / 100.0f, 0.0f, 1.0f);
        if (w == 0.0f || w == 1.0f) {  // a limb fully in one mode, the usual case: no blending
            s.world[st.out] = s.world[w == 0.0f ? st.a : st.b];
            return;
        }
        s.world[st.out] = to_mat4(blend(to_rigid(s.world[st.a]), to_rigid(s.world[st.b]), w));
    }

    void operator()(const FollowStep& st) const { s.world[st.node] = affine_mul(s.world[st.source], st.delta); }

    void operator()(const TwistStep& st) const {
        if (!options.twist) {  // switched off for teaching: the bone above's frame, at the twist joint's place
            glm::mat4 m = s.world[st.from];
            m[3] = glm::vec4(glm::mix(origin_of(s.world[st.from]), origin_of(s.world[st.to]), st.fraction), 1.0f);
            s.world[st.node] = m;
            return;
        }
        // The part of `to`'s rotation about the bone axis (X), relative to `from`, spread by fraction.
        const glm::mat4& from = s.world[st.from];
        const glm::quat rel = glm::quat_cast(glm::mat3(rigid_inverse(st.rest_relation) * rigid_inverse(from) * s.world[st.to]));
        const SwingTwist st_split = swing_twist(rel, glm::vec3(1, 0, 0));
        const glm::quat part = glm::slerp(glm::quat(1, 0, 0, 0), st_split.twist, st.fraction);
        glm::mat4 m = from * glm::mat4_cast(part);
        m[3] = glm::vec4(glm::mix(origin_of(s.world[st.from]), origin_of(s.world[st.to]), st.fraction), 1.0f);
        s.world[st.node] = m;
    }

    void operator()(const SpaceStep& st) const {
        glm::mat4 space;
        const float value = attribute(pose, st.attribute, 0.0f);
        if (st.blend) {
            const float w = std::clamp(value / 100.0f, 0.0f, 1.0f);
            space = to_mat4(blend(to_rigid(s.world[st.targets[0]] * st.offsets[0]), to_rigid(s.world[st.targets[1]] * st.offsets[1]), w));
        } else {
            const int k = std::clamp(int(std::lround(value)), 0, st.count - 1);
            space = s.world[st.targets[k]] * st.offsets[k];
        }
        if (st.orient_only) space[3] = (s.world[st.targets[0]] * st.offsets[0])[3];
        s.world[st.node] = space * local_motion(rig, pose, s, st.node);
    }

    void operator()(const SplineIkStep& st) const { evaluate_spline(st); }

    void operator()(const CustomStep& st) const { st.run(st, rig, pose, s); }

    void evaluate_spline(const SplineIkStep& st) const;
};

void StepRunner::evaluate_spline(const SplineIkStep& st) const {
    const glm::mat4& a = s.world[st.start];
    const glm::mat4& b = s.world[st.end];
    if (!options.spline) {  // switched off for teaching: the chain rides the start control rigidly
        const glm::mat4 carry = a * rigid_inverse(rig.nodes[st.start].rest);
        for (int i = 0; i < st.count; ++i) s.world[st.joints[i]] = carry * rig.nodes[st.joints[i]].rest;
        return;
    }
    const SplineIkInput in = spline_ik_input(rig, pose, s, st, options);
    std::array<glm::vec3, 16> positions;
    std::array<float, 16> params;
    solve_spline_ik(in, std::span<glm::vec3>(positions.data(), size_t(st.count)), std::span<float>(params.data(), size_t(st.count)));
    // Up vectors (Z) blend from the start frame to the end frame; the twist attribute spreads
    // from nothing at the start to all of it at the end, both by the joints' rest arc length
    // (t = 0 at the first joint, 1 at the last).
    const float twist = glm::radians(attribute(pose, st.twist, 0.0f));
    const glm::quat qa = glm::quat_cast(glm::mat3(a)), qb = glm::quat_cast(glm::mat3(b));
    float total = 0.0f, along = 0.0f;
    for (int i = 0; i + 1 < st.count; ++i) total += st.lengths[i];
    for (int i = 0; i < st.count; ++i) {
        if (i > 0) along += st.lengths[i - 1];
        const float t = total > 0.0f ? along / total : (st.count > 1 ? float(i) / float(st.count - 1) : 0.0f);
        const glm::quat q = glm::slerp(qa, qb, t) * glm::angleAxis(twist * t, glm::vec3(1, 0, 0));
        if (i == st.count - 1) {  // the last joint turns with the end control
            glm::mat4 m = glm::mat4_cast(qb * glm::angleAxis(twist, glm::vec3(1, 0, 0)));
            m[3] = glm::vec4(positions[i], 1.0f);
            s.world[st.joints[i]] = m;
            break;
        }
        const glm::vec3 aim = positions[i + 1] - positions[i];
        const glm::vec3 z = q * glm::vec3(0, 0, 1);
        s.world[st.joints[i]] = aim_frame(positions[i], aim, glm::cross(z, aim), 1.0f);
    }
}

}  // namespace

void evaluate(const Rig& rig, const RigPose& pose, RigState& state) { evaluate(rig, pose, state, EvaluateOptions{}); }

void evaluate(const Rig& rig, const RigPose& pose, RigState& state, const EvaluateOptions& options) {
    std::fill(state.driven.begin(), state.driven.end(), glm::vec3(0.0f));
    const StepRunner runner{rig, pose, state, options};
    for (const RigStep& step : rig.steps) std::visit(runner, step);
}

void evaluate_steps(const Rig& rig, const RigPose& pose, RigState& state, size_t first, size_t last,
                    const EvaluateOptions& options) {
    const StepRunner runner{rig, pose, state, options};
    for (size_t i = first; i < std::min(last, rig.steps.size()); ++i) std::visit(runner, rig.steps[i]);
}

void spring_target(const Rig& rig, const RigPose& pose, RigState& s, const TwoBoneIkStep& st) {
    if (st.spring < 0) return;
    const float w = std::clamp(attribute(pose, st.spring, 0.0f) / 100.0f, 0.0f, 1.0f);
    if (w == 0.0f) return;
    // The mid joint's angle from the rest bone lengths a, b and the root-target distance x.
    const glm::vec3 m0 = origin_of(rig.nodes[st.lower].rest);
    const float a = glm::length(m0 - origin_of(rig.nodes[st.upper].rest)), b = glm::length(origin_of(rig.nodes[st.end].rest) - m0);
    if (a <= 0.0f || b <= 0.0f) return;
    const auto mid_angle = [&](float x) {
        x = std::clamp(x, std::abs(a - b), a + b);
        return std::acos(std::clamp((a * a + b * b - x * x) / (2.0f * a * b), -1.0f, 1.0f));
    };
    const float rest_angle = st.spring_rest_angle;
    const glm::vec3 root = origin_of(parent_world(rig, s, st.upper) * rig.nodes[st.upper].offset);
    const glm::mat4& pivot = s.world[st.spring_pivot];
    const glm::vec3 p = origin_of(pivot), axis = st.spring_sign * glm::normalize(glm::vec3(pivot[0]));
    const glm::vec3 arm = origin_of(s.world[st.target]) - p;
    // The mid joint's fold past rest with the target turned by phi (negative: straighter).
    const auto fold = [&](float phi) { return rest_angle - mid_angle(glm::length(p + glm::angleAxis(phi, axis) * arm - root)); };
    // phi = w fold(phi): g(phi) = phi - w fold(phi) rises with phi (turning the target away
    // from the root unfolds the leg), and g(0) and g(w fold(0)) have opposite signs, so
    // bisect between 0 and w fold(0), within 90 degrees either way.
    const float start = std::clamp(w * fold(0.0f), -1.5707964f, 1.5707964f);
    if (start == 0.0f) return;
    float lo = std::min(0.0f, start), hi = std::max(0.0f, start);
    for (int i = 0; i < 16; ++i) {  // to 90 / 2^16 degrees
        const float mid = 0.5f * (lo + hi);
        (mid - w * fold(mid) < 0.0f ? lo : hi) = mid;
    }
    const float phi = 0.5f * (lo + hi);
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), p) * glm::mat4_cast(glm::angleAxis(phi, axis)) * glm::translate(glm::mat4(1.0f), -p);
    s.world[st.target] = turn * s.world[st.target];
}

glm::vec3 default_pole(const Rig& rig, const RigState& state, const TwoBoneIkStep& st) {
    const glm::vec3 root = origin_of(rig.nodes[st.upper].rest), mid = origin_of(rig.nodes[st.lower].rest);
    const glm::vec3 line = origin_of(rig.nodes[st.end].rest) - root;
    const float len2 = std::max(glm::dot(line, line), 1e-20f);
    glm::vec3 bend = (mid - root) - line * (glm::dot(mid - root, line) / len2);  // rest mid off the root-end line
    const float chain = glm::length(mid - root) + glm::length(origin_of(rig.nodes[st.end].rest) - mid);
    // A straight rest chain has no plane: the rest pole's side is the one the build chose.
    if (glm::dot(bend, bend) < 1e-12f * len2) bend = origin_of(rig.nodes[st.pole].rest) - root;
    bend = glm::normalize(bend + glm::vec3(1e-12f)) * chain;
    // Carried by the limb's parent: the turn from the upper joint's rest frame to its unposed frame now.
    const glm::mat4 upper_now = parent_world(rig, state, st.upper) * rig.nodes[st.upper].offset;
    const glm::mat3 turn = glm::mat3(upper_now) * glm::transpose(glm::mat3(rig.nodes[st.upper].rest));
    return origin_of(upper_now) + turn * bend;
}

TwoBoneIkInput two_bone_ik_input(const Rig& rig, const RigPose& pose, const RigState& s, const TwoBoneIkStep& st,
                                 const EvaluateOptions& options) {
    const glm::mat4 upper_rest_world = parent_world(rig, s, st.upper) * rig.nodes[st.upper].offset;
    TwoBoneIkInput in;
    in.root = origin_of(upper_rest_world);
    // Bone lengths at rest, carried by the chain's offsets.
    const glm::vec3 a = origin_of(rig.nodes[st.lower].rest) - origin_of(rig.nodes[st.upper].rest);
    const glm::vec3 b = origin_of(rig.nodes[st.end].rest) - origin_of(rig.nodes[st.lower].rest);
    in.mid = in.root + a;
    in.end = in.mid + b;
    in.target = origin_of(s.world[st.target]);
    in.pole = options.pole ? origin_of(s.world[st.pole]) : default_pole(rig, s, st);
    in.stretch = options.stretch && attribute(pose, st.stretch, 0.0f) > 0.5f;
    in.lock = std::clamp(attribute(pose, st.lock, 0.0f) / 100.0f, 0.0f, 1.0f);
    in.bend_hint = glm::normalize(in.pole - in.root + glm::vec3(1e-9f));
    return in;
}

SplineIkInput spline_ik_input(const Rig& rig, const RigPose& pose, const RigState& s, const SplineIkStep& st,
                              const EvaluateOptions& options) {
    const glm::mat4& a = s.world[st.start];
    const glm::mat4& b = s.world[st.end];
    const glm::vec3 p0 = origin_of(a), p3 = origin_of(b);
    const float chord = glm::length(p3 - p0);
    // Handles along each control's X axis (the chain direction at rest).
    SplineIkInput in;
    in.curve = {p0, p0 + glm::normalize(glm::vec3(a[0])) * (st.tangent * chord),
                p3 - glm::normalize(glm::vec3(b[0])) * (st.tangent * chord), p3};
    in.rest_lengths = std::span<const float>(st.lengths.data(), size_t(std::max(st.count - 1, 0)));
    in.rest_curve_length = st.rest_length;
    in.stretch = options.stretch && attribute(pose, st.stretch, 1.0f) > 0.5f;
    return in;
}

}  // namespace rs
