// Overlay geometry of an explanation: world-space lines, plots built in the camera's plane.
#include "render/teach_overlay.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rs {

namespace {

// Lines two pixels wide (GL core draws one-pixel lines only): each is drawn again shifted by
// a pixel across the screen, so the overlay reads over the mesh and the controls.
struct Lines {
    std::vector<OverlayLine>& out;
    glm::vec3 across_u{0.0f}, across_v{0.0f};  // one pixel along the camera's right and up
    void add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& c) {
        out.push_back({a, b, c});
        out.push_back({a + across_u, b + across_u, c});
        out.push_back({a + across_v, b + across_v, c});
    }
    void cross(const glm::vec3& p, const glm::vec3& u, const glm::vec3& v, float r, const glm::vec4& c) {
        add(p - u * r, p + u * r, c);
        add(p - v * r, p + v * r, c);
    }
    void circle(const glm::vec3& p, const glm::vec3& u, const glm::vec3& v, float r, const glm::vec4& c, int n = 24) {
        for (int i = 0; i < n; ++i) {
            const float a0 = 6.2831853f * float(i) / float(n), a1 = 6.2831853f * float(i + 1) / float(n);
            add(p + r * (std::cos(a0) * u + std::sin(a0) * v), p + r * (std::cos(a1) * u + std::sin(a1) * v), c);
        }
    }
};

glm::vec4 faded(glm::vec4 c, float alpha) { return {c.r, c.g, c.b, alpha}; }

void two_bone(Lines& l, const TwoBoneIkReadout& r, const glm::vec3& u, const glm::vec3& v, float mark) {
    // The triangle: A (root to mid) and B (mid to end) bright, X (root to target) paler; the part
    // of X beyond the chain's length C in the stretch colour.
    l.add(r.root, r.mid, kTeachBoneColor);
    l.add(r.mid, r.end_position, kTeachBoneColor);
    const glm::vec3 aim = r.x > 1e-9f ? (r.target - r.root) / r.x : glm::vec3(0.0f);
    if (r.x > r.c) {
        l.add(r.root, r.root + aim * r.c, kTeachReachColor);
        l.add(r.root + aim * r.c, r.target, kTeachStretchColor);
    } else {
        l.add(r.root, r.target, kTeachReachColor);
    }
    for (const glm::vec3& p : {r.root, r.mid, r.end_position}) l.circle(p, u, v, mark, kTeachBoneColor, 16);
    // The pole vector from the root-target line, and the pole plane's outline (root, target, pole).
    const glm::vec3 foot = r.pole - r.pole_vector;
    l.add(foot, r.pole, kTeachPoleColor);
    l.cross(r.pole, u, v, mark, kTeachPoleColor);
    const glm::vec4 plane = faded(kTeachPoleColor, 0.45f);
    l.add(r.root, r.pole, plane);
    l.add(r.target, r.pole, plane);
    // The lock's pull: from where the unlocked mid would be to where the lock put it.
    if (glm::length(r.lock_pull) > 1e-6f) l.add(r.mid - r.lock_pull, r.mid, kTeachStretchColor);
}

void spline(Lines& l, const SplineIkReadout& r, const glm::vec3& u, const glm::vec3& v, float mark) {
    const CubicBezier& c = r.curve;
    const int n = 48;
    for (int i = 0; i < n; ++i)
        l.add(bezier_point(c, float(i) / n), bezier_point(c, float(i + 1) / n), kTeachCurveColor);
    const glm::vec4 hull = faded(kTeachCurveColor, 0.5f);
    l.add(c.p0, c.p1, hull);
    l.add(c.p1, c.p2, hull);
    l.add(c.p2, c.p3, hull);
    for (const glm::vec3& p : {c.p0, c.p1, c.p2, c.p3}) l.cross(p, u, v, mark, kTeachCurveColor);
    for (const glm::vec3& p : r.positions) l.circle(p, u, v, 0.6f * mark, kTeachBoneColor, 12);
}

// One plot per attribute, beside the control: input across, output up, every curve the
// attribute drives, the current value marked on each, and the driven joints ringed.
void driven_plots(Lines& l, const Rig& rig, const RigState& state, const std::vector<DrivenReadout>& driven,
                  const glm::vec3& anchor, const glm::vec3& u, const glm::vec3& v, float size) {
    std::map<int, std::vector<const DrivenReadout*>> by_attribute;
    for (const DrivenReadout& r : driven) by_attribute[r.attribute].push_back(&r);
    // The attributes the student has moved (at most four plots), or the first one at rest.
    std::vector<int> shown;
    for (const auto& [attribute, curves] : by_attribute)
        if (curves.front()->input != rig.attributes[size_t(attribute)].default_value && shown.size() < 4) shown.push_back(attribute);
    if (shown.empty() && !by_attribute.empty()) shown.push_back(by_attribute.begin()->first);
    int row = 0;
    for (const int attribute : shown) {
        const std::vector<const DrivenReadout*>& curves = by_attribute[attribute];
        const RigAttribute& a = rig.attributes[size_t(attribute)];
        float ymax = 1e-3f;
        for (const DrivenReadout* r : curves)
            for (const glm::vec2& s : r->samples) ymax = std::max(ymax, std::fabs(s.y));
        const glm::vec3 origin = anchor + u * (0.6f * size) - v * (float(row) * 0.75f * size);  // the plot's centre
        const float w = size, h = 0.5f * size;
        auto at = [&](float x, float y) {
            return origin + u * (w * ((x - a.min) / std::max(a.max - a.min, 1e-6f) - 0.5f)) + v * (0.5f * h * y / ymax);
        };
        l.add(at(a.min, 0.0f), at(a.max, 0.0f), kTeachFaintColor);              // output 0
        l.add(origin - v * (0.5f * h), origin + v * (0.5f * h), kTeachFaintColor);  // input 0 (mid-range)
        for (const DrivenReadout* r : curves) {
            for (size_t i = 1; i < r->samples.size(); ++i)
                l.add(at(r->samples[i - 1].x, r->samples[i - 1].y), at(r->samples[i].x, r->samples[i].y), kTeachCurveColor);
            const glm::vec3 p = at(r->input, r->output);
            l.circle(p, u, v, 0.04f * size, kTeachMarkColor, 12);
            const glm::vec3 joint(state.world[size_t(r->node)][3]);
            if (std::fabs(r->output) > 1e-6f && !r->muted) l.circle(joint, u, v, 0.06f * size, kTeachMarkColor, 16);
        }
        ++row;
    }
}

void blend(Lines& l, const BlendReadout& r, const RigState& state, float axis) {
    // Each candidate's frame faintly, the result's bright, and a line from the result to each.
    const glm::mat4& out = state.world[size_t(r.node)];
    const glm::vec3 p(out[3]);
    for (int k = 0; k < r.count; ++k) {
        const glm::mat4& m = r.candidate_world[size_t(k)];
        const glm::vec3 q(m[3]);
        for (int i = 0; i < 3; ++i) l.add(q, q + glm::normalize(glm::vec3(m[i])) * axis, kTeachFaintColor);
        l.add(p, q, faded(kTeachFaintColor, 0.3f));
    }
    for (int i = 0; i < 3; ++i) l.add(p, p + glm::normalize(glm::vec3(out[i])) * axis, kTeachMarkColor);
}

}  // namespace

void teach_overlay_lines(const Rig& rig, const RigState& state, const Explanation& e, const Camera& camera, int height,
                         float size, std::vector<OverlayLine>& out) {
    if (e.control < 0) return;
    const glm::mat4 view = camera.view_matrix();
    const glm::vec3 u(view[0][0], view[1][0], view[2][0]), v(view[0][1], view[1][1], view[2][1]);  // camera right, up
    const glm::vec3 anchor(state.world[size_t(rig.controls[size_t(e.control)].node)][3]);
    const float pixel = camera.pixel_size_at(anchor, height);
    Lines l{out, u * pixel, v * pixel};
    const float mark = 0.05f * size;
    for (const TwoBoneIkReadout& r : e.two_bone) two_bone(l, r, u, v, mark);
    for (const SplineIkReadout& r : e.splines) spline(l, r, u, v, mark);
    for (const BlendReadout& r : e.blends) blend(l, r, state, 0.2f * size);
    driven_plots(l, rig, state, e.driven, anchor, u, v, size);
}

}  // namespace rs
