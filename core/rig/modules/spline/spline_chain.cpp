// The spline IK mechanism (add_spline_ik, shared with the neck module):
//   - two MCH handle nodes, one under the start control and one under the end control, at the
//     chain's first and last joints, with X along the chain's first and last bones (the
//     curve's tangents there) and Z towards the character's left (the centre convention);
//   - the rest curve: a cubic Bezier from handle to handle, handles along those X axes, their
//     length a fraction of the chord fitted so the rest curve passes as close to the joints as a
//     single cubic can;
//   - one MCH node per joint, written by the SplineIkStep: on the curve at the joint's rest arc
//     length (its nearest point on the rest curve), X towards the next one, the first joint
//     turned like the start handle and the last like the end handle;
//   - the joints need not lie exactly on one cubic, so each joint hangs from its curve node
//     with the rest offset between them (measured by evaluating the mechanism at rest): at rest
//     every joint is exactly where the skeleton puts it, and under motion it rides the curve.
#include "core/rig/modules/spline/spline_chain.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/rig_builder.h"
#include "core/rig/spline_ik.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

// A centre frame at `at` with X along `x` and Z towards the character's left (+X world),
// as the skeleton orients centre joints.
glm::mat4 centre_frame(const glm::vec3& x_dir, const glm::vec3& at) {
    const glm::vec3 x = glm::normalize(x_dir);
    glm::vec3 z = glm::vec3(1, 0, 0) - x * x.x;
    z = glm::length(z) > 1e-4f ? glm::normalize(z) : glm::normalize(glm::cross(x, glm::vec3(0, 0, 1)));
    return frame_at(glm::mat4(glm::mat3(x, glm::cross(z, x), z)), at);
}

CubicBezier rest_curve(const glm::vec3& p0, const glm::vec3& x0, const glm::vec3& p3, const glm::vec3& x3, float tangent) {
    const float chord = glm::length(p3 - p0);
    return {p0, p0 + x0 * (tangent * chord), p3 - x3 * (tangent * chord), p3};
}

// The parameter of the curve point nearest to p: a dense scan, then a golden-section search in
// the bracketing interval (distance is unimodal there for a smooth curve).
float nearest_param(const CubicBezier& c, const glm::vec3& p) {
    constexpr int kScan = 256;
    int best = 0;
    float best_d = 1e30f;
    for (int i = 0; i <= kScan; ++i) {
        const float d = glm::length(bezier_point(c, float(i) / kScan) - p);
        if (d < best_d) best_d = d, best = i;
    }
    float lo = float(std::max(best - 1, 0)) / kScan, hi = float(std::min(best + 1, kScan)) / kScan;
    const float g = 0.6180339887f;
    for (int it = 0; it < 40; ++it) {
        const float a = hi - g * (hi - lo), b = lo + g * (hi - lo);
        if (glm::length(bezier_point(c, a) - p) < glm::length(bezier_point(c, b) - p)) hi = b;
        else lo = a;
    }
    return 0.5f * (lo + hi);
}

// Arc length of the curve from p0 to parameter t: the length of the sub-curve on [0, t]
// (de Casteljau split).
float length_to(const CubicBezier& c, float t) {
    const glm::vec3 a = glm::mix(c.p0, c.p1, t), b = glm::mix(c.p1, c.p2, t), d = glm::mix(c.p2, c.p3, t);
    const glm::vec3 ab = glm::mix(a, b, t), bd = glm::mix(b, d, t);
    return bezier_length(CubicBezier{c.p0, a, ab, glm::mix(ab, bd, t)});
}

float max_distance(const CubicBezier& c, const std::vector<glm::vec3>& points) {
    float worst = 0.0f;
    for (size_t i = 1; i + 1 < points.size(); ++i)
        worst = std::max(worst, glm::length(bezier_point(c, nearest_param(c, points[i])) - points[i]));
    return worst;
}

}  // namespace

// The spline IK mechanism over `chain` (skeleton joints, parent to child, 2..16 of them) from
// the start control node to the end control node; see the file comment. Returns the curve
// node of each joint (MCH, rest = its evaluated rest), whose world matrices the SplineIkStep
// writes. `stretch` and `twist` are attributes (-1 for none). Also used by the neck module.
std::vector<int> add_spline_ik(RigBuilder& b, const ModuleContext& ctx, const std::string& prefix,
                               const std::vector<int>& chain, int start_control_node, int end_control_node,
                               int stretch, int twist) {
    const Skeleton& skel = ctx.skeleton;
    const int n = int(chain.size());
    std::vector<glm::vec3> points;
    for (int j : chain) points.push_back(skel.joints[j].position());
    const glm::vec3 x0 = glm::normalize(points[1] - points[0]);
    const glm::vec3 x3 = glm::normalize(points[n - 1] - points[n - 2]);

    // Handles: the curve's end frames, riding the controls.
    const int start = b.add_node(prefix + "SplineStart_mch", start_control_node, Layer::Mch, centre_frame(x0, points[0]));
    b.fk(start);
    const int end = b.add_node(prefix + "SplineEnd_mch", end_control_node, Layer::Mch, centre_frame(x3, points[n - 1]));
    b.fk(end);

    // The handle length (a fraction of the chord) that brings the rest curve nearest to the
    // inner joints, a third of the chord where that makes no difference (a straight chain):
    // long handles bend smoothly, short ones kink at the ends.
    const float chord = glm::length(points[n - 1] - points[0]);
    auto score = [&](float t) {
        return max_distance(rest_curve(points[0], x0, points[n - 1], x3, t), points) + 0.01f * chord * std::abs(t - 0.33f);
    };
    float tangent = 0.33f, best = score(tangent);
    for (int k = 5; k <= 60; ++k) {
        const float t = 0.01f * float(k);
        const float d = score(t);
        if (d < best) best = d, tangent = t;
    }
    const CubicBezier curve = rest_curve(points[0], x0, points[n - 1], x3, tangent);
    const float c0 = bezier_length(curve);

    // Rest arc lengths: the first joint at the start, the last at the end, the others at their
    // nearest curve points (kept in order along the curve).
    std::vector<float> arc(n, 0.0f);
    arc[n - 1] = c0;
    for (int i = 1; i + 1 < n; ++i) arc[i] = length_to(curve, nearest_param(curve, points[i]));
    const float min_gap = 1e-4f * c0;
    for (int i = 1; i < n; ++i) arc[i] = std::max(arc[i], arc[i - 1] + min_gap);

    SplineIkStep step{};
    step.start = start;
    step.end = end;
    step.count = n;
    step.rest_length = c0;
    step.stretch = stretch;
    step.twist = twist;
    step.tangent = tangent;
    step.joints.fill(-1);
    step.lengths.fill(0.0f);
    std::vector<int> nodes;
    for (int i = 0; i < n; ++i) {
        const Joint& jt = skel.joints[chain[i]];
        const int parent = i == 0 ? start : nodes.back();
        nodes.push_back(b.add_node(prefix + name_part(jt.name) + "Spline_mch", parent, Layer::Mch, jt.rest));
        step.joints[i] = nodes.back();
        if (i + 1 < n) step.lengths[i] = arc[i + 1] - arc[i];
    }
    b.add_step(step);

    // Measure the mechanism at rest: the curve nodes' rest frames are what it computes there.
    Rig& rig = b.rig();
    RigState state;
    state.resize(rig);
    evaluate(rig, rest_pose(rig), state);
    for (int node : nodes) {
        RigNode& nd = rig.nodes[node];
        nd.rest = state.world[node];
        nd.offset = glm::inverse(rig.nodes[nd.parent].rest) * nd.rest;
    }
    return nodes;
}

}  // namespace rs
