#include "render/rig_drawing.h"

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

void add_box(LineBatch& lines, const glm::mat4& w, float r, const glm::vec4& color) {
    glm::vec3 c[8];
    for (int i = 0; i < 8; ++i) c[i] = glm::vec3(w * glm::vec4(i & 1 ? r : -r, i & 2 ? r : -r, i & 4 ? r : -r, 1.0f));
    const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) lines.add(c[e[0]], c[e[1]], color);
}

void add_diamond(LineBatch& lines, const glm::mat4& w, float r, const glm::vec4& color) {
    const glm::vec3 o(w[3]);
    const glm::vec3 axes[3] = {glm::vec3(w[0]) * r, glm::vec3(w[1]) * r, glm::vec3(w[2]) * r};
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b)
            for (int sa : {-1, 1})
                for (int sb : {-1, 1}) lines.add(o + float(sa) * axes[a], o + float(sb) * axes[b], color);
}

void add_polygon(LineBatch& lines, const glm::mat4& w, const glm::vec3* points, int n, const glm::vec4& color) {
    for (int i = 0; i < n; ++i)
        lines.add(glm::vec3(w * glm::vec4(points[i], 1.0f)), glm::vec3(w * glm::vec4(points[(i + 1) % n], 1.0f)), color);
}

}  // namespace

void add_control_curve(LineBatch& lines, const RigControl& c, const glm::mat4& w, const glm::vec4& color) {
    const glm::vec3 o(w[3]);
    const glm::vec3 x = glm::normalize(glm::vec3(w[0])), y = glm::normalize(glm::vec3(w[1])), z = glm::normalize(glm::vec3(w[2]));
    const float r = c.size;
    switch (c.shape) {
        case ControlShape::Circle: lines.add_circle(o, y, z, r, color, 32); break;  // around the bone (X)
        case ControlShape::Box: add_box(lines, w, r, color); break;
        case ControlShape::Diamond: add_diamond(lines, w, r, color); break;
        case ControlShape::Square: {  // flat on the ground plane of its frame
            const glm::vec3 p[4] = {{-r, 0, -r}, {r, 0, -r}, {r, 0, r}, {-r, 0, r}};
            add_polygon(lines, w, p, 4, color);
            break;
        }
        case ControlShape::BodyOutline: lines.add_circle(o, glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), r, color, 48); break;
        case ControlShape::Arrows: {  // four arrows: translate
            for (const glm::vec3& d : {x, -x, z, -z}) {
                const glm::vec3 tip = o + d * r, side = glm::cross(d, y) * (0.3f * r);
                lines.add(o, tip, color);
                lines.add(tip, tip - d * (0.3f * r) + side, color);
                lines.add(tip, tip - d * (0.3f * r) - side, color);
            }
            break;
        }
        case ControlShape::Gear: {  // a toothed ring: a switch, not a transform
            glm::vec3 p[24];
            for (int i = 0; i < 24; ++i) {
                const float a = 2.0f * float(M_PI) * i / 24.0f, rr = (i % 2) ? r : r * 0.75f;
                p[i] = glm::vec3(std::cos(a) * rr, std::sin(a) * rr, 0.0f);
            }
            add_polygon(lines, w, p, 24, color);
            break;
        }
    }
}

void add_controls(LineBatch& lines, const Rig& rig, const RigState& state, int selected) {
    for (size_t i = 0; i < rig.controls.size(); ++i) {
        const RigControl& c = rig.controls[i];
        add_control_curve(lines, c, state.world[c.node], control_color(c, int(i) == selected));
    }
}

}  // namespace rs
