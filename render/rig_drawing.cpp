#include "render/rig_drawing.h"

#include <algorithm>
#include <cmath>

namespace rs {

glm::vec4 control_color(const RigControl& c, bool selected) {
    if (selected) return control_colors::selected;
    return c.side == Side::Left ? control_colors::left : c.side == Side::Right ? control_colors::right : control_colors::centre;
}

void add_bones(LineBatch& lines, const Rig& rig, const RigState& state) {
    const Skeleton& s = rig.skeleton;
    for (size_t j = 0; j < s.joints.size(); ++j) {
        const glm::vec3 p(state.world[rig.deform_nodes[j]][3]);
        if (s.joints[j].parent >= 0)
            lines.add(glm::vec3(state.world[rig.deform_nodes[s.joints[j].parent]][3]), p, control_colors::bone);
        // A small cross marks the joint.
        const float r = rig.height * 0.006f;
        lines.add(p - glm::vec3(r, 0, 0), p + glm::vec3(r, 0, 0), control_colors::bone);
        lines.add(p - glm::vec3(0, r, 0), p + glm::vec3(0, r, 0), control_colors::bone);
    }
}

namespace {

using Segments = std::vector<glm::vec3>;  // pairs of end points

void circle(Segments& out, const glm::vec3& o, const glm::vec3& u, const glm::vec3& v, float r, int n) {
    for (int i = 0; i < n; ++i) {
        const float a0 = 2.0f * float(M_PI) * i / n, a1 = 2.0f * float(M_PI) * (i + 1) / n;
        out.push_back(o + r * (std::cos(a0) * u + std::sin(a0) * v));
        out.push_back(o + r * (std::cos(a1) * u + std::sin(a1) * v));
    }
}

void box(Segments& out, const glm::mat4& w, float r) {
    glm::vec3 c[8];
    for (int i = 0; i < 8; ++i) c[i] = glm::vec3(w * glm::vec4(i & 1 ? r : -r, i & 2 ? r : -r, i & 4 ? r : -r, 1.0f));
    const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) out.insert(out.end(), {c[e[0]], c[e[1]]});
}

void diamond(Segments& out, const glm::mat4& w, float r) {
    const glm::vec3 o(w[3]);
    const glm::vec3 axes[3] = {glm::vec3(w[0]) * r, glm::vec3(w[1]) * r, glm::vec3(w[2]) * r};
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b)
            for (int sa : {-1, 1})
                for (int sb : {-1, 1}) out.insert(out.end(), {o + float(sa) * axes[a], o + float(sb) * axes[b]});
}

void polygon(Segments& out, const glm::mat4& w, const glm::vec3* points, int n) {
    for (int i = 0; i < n; ++i)
        out.insert(out.end(), {glm::vec3(w * glm::vec4(points[i], 1.0f)), glm::vec3(w * glm::vec4(points[(i + 1) % n], 1.0f))});
}

}  // namespace

void control_curve_segments(const RigControl& c, const glm::mat4& w, std::vector<glm::vec3>& out) {
    const glm::vec3 o(w[3]);
    const glm::vec3 x = glm::normalize(glm::vec3(w[0])), y = glm::normalize(glm::vec3(w[1])), z = glm::normalize(glm::vec3(w[2]));
    const float r = c.size;
    switch (c.shape) {
        case ControlShape::Circle: circle(out, o, y, z, r, 32); break;  // around the bone (X)
        case ControlShape::Box: box(out, w, r); break;
        case ControlShape::Diamond: diamond(out, w, r); break;
        case ControlShape::Square: {  // flat on the ground plane of its frame
            const glm::vec3 p[4] = {{-r, 0, -r}, {r, 0, -r}, {r, 0, r}, {-r, 0, r}};
            polygon(out, w, p, 4);
            break;
        }
        case ControlShape::BodyOutline: circle(out, o, glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), r, 48); break;
        case ControlShape::Arrows: {  // four arrows: translate
            for (const glm::vec3& d : {x, -x, z, -z}) {
                const glm::vec3 tip = o + d * r, side = glm::cross(d, y) * (0.3f * r);
                out.insert(out.end(), {o, tip, tip, tip - d * (0.3f * r) + side, tip, tip - d * (0.3f * r) - side});
            }
            break;
        }
        case ControlShape::Gear: {  // a toothed ring: a switch, not a transform
            glm::vec3 p[24];
            for (int i = 0; i < 24; ++i) {
                const float a = 2.0f * float(M_PI) * i / 24.0f, rr = (i % 2) ? r : r * 0.75f;
                p[i] = glm::vec3(std::cos(a) * rr, std::sin(a) * rr, 0.0f);
            }
            polygon(out, w, p, 24);
            break;
        }
    }
}

void add_control_curve(LineBatch& lines, const RigControl& c, const glm::mat4& w, const glm::vec4& color) {
    static thread_local std::vector<glm::vec3> segments;  // reused: no allocation per frame
    segments.clear();
    control_curve_segments(c, w, segments);
    for (size_t i = 0; i + 1 < segments.size(); i += 2) lines.add(segments[i], segments[i + 1], color);
}

glm::vec4 dimmed(const glm::vec4& color) { return glm::vec4(glm::mix(glm::vec3(color), glm::vec3(0.32f, 0.33f, 0.35f), 0.7f), color.a); }

void add_controls(LineBatch& lines, const Rig& rig, const RigState& state, const std::vector<int>& selected,
                  const std::vector<ControlLook>* looks) {
    for (size_t i = 0; i < rig.controls.size(); ++i) {
        const RigControl& c = rig.controls[i];
        const ControlLook look = looks && i < looks->size() ? (*looks)[i] : ControlLook::Normal;
        if (look == ControlLook::Hidden) continue;
        const bool is_selected = std::find(selected.begin(), selected.end(), int(i)) != selected.end();
        const glm::vec4 color = control_color(c, is_selected);
        add_control_curve(lines, c, state.world[c.node], look == ControlLook::Dimmed && !is_selected ? dimmed(color) : color);
    }
}

}  // namespace rs
