#include "ui/picker_layout.h"

#include "core/rig/module_registry.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

constexpr float kMargin = 10.0f;

// A rig with a module drawn from the side (a quadruped's hind leg) is seen from its left.
bool side_view(const Rig& rig) {
    return std::any_of(rig.modules.begin(), rig.modules.end(),
                       [](const RigModule& m) { return find_module_type(m.type).traits.picker_side_view; });
}

int module_of(const Rig& rig, const RigControl& c) {
    for (size_t m = 0; m < rig.modules.size(); ++m)
        if (rig.modules[m].name == c.module) return int(m);
    return -1;
}

float radius_of(const RigControl& c, bool in_hand) {
    if (c.kind == "root" || c.kind == "body") return 9.0f;
    return in_hand ? 5.5f : 6.0f;
}

// Scales and centres the points into the rectangle (x, y, w, h), keeping their proportions.
void fit(std::vector<PickerButton*>& buttons, const std::vector<glm::vec2>& points, const glm::vec4& rect) {
    if (points.empty()) return;
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec2& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec2 size = glm::max(hi - lo, glm::vec2(1e-6f));
    const glm::vec2 room(rect.z - 2.0f * kMargin, rect.w - 2.0f * kMargin);
    const float scale = std::min(room.x / size.x, room.y / size.y);
    const glm::vec2 offset = glm::vec2(rect.x, rect.y) + 0.5f * glm::vec2(rect.z, rect.w) - 0.5f * (lo + hi) * scale;
    for (size_t i = 0; i < buttons.size(); ++i) buttons[i]->center = points[i] * scale + offset;
}

// Pushes overlapping buttons apart (half the overlap each, a few passes), inside the rectangle.
void separate(std::vector<PickerButton*>& buttons, const glm::vec4& rect) {
    for (int pass = 0; pass < 60; ++pass) {
        bool moved = false;
        for (size_t i = 0; i < buttons.size(); ++i)
            for (size_t j = i + 1; j < buttons.size(); ++j) {
                glm::vec2 d = buttons[j]->center - buttons[i]->center;
                const float need = buttons[i]->radius + buttons[j]->radius + 1.5f, dist = glm::length(d);
                if (dist >= need) continue;
                // Coincident buttons part along a direction that differs per pair (deterministic).
                d = dist > 1e-4f ? d / dist : glm::vec2(std::cos(2.4f * float(j)), std::sin(2.4f * float(j)));
                buttons[i]->center -= d * (0.5f * (need - dist));
                buttons[j]->center += d * (0.5f * (need - dist));
                moved = true;
            }
        for (PickerButton* b : buttons)
            b->center = glm::clamp(b->center, glm::vec2(rect.x, rect.y) + b->radius, glm::vec2(rect.x + rect.z, rect.y + rect.w) - b->radius);
        if (!moved) break;
    }
}

void place_group(std::vector<PickerButton*>& buttons, const std::vector<glm::vec2>& points, const glm::vec4& rect) {
    fit(buttons, points, rect);
    separate(buttons, rect);
}

}  // namespace

PickerLayout make_picker_layout(const Rig& rig) {
    PickerLayout layout;
    const bool quad = side_view(rig);
    layout.buttons.resize(rig.controls.size());
    std::vector<PickerButton*> body, hands[2];  // hands: 0 right (drawn on the left), 1 left
    std::vector<glm::vec2> body_points, hand_points[2];
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        const RigControl& ctrl = rig.controls[c];
        const int m = module_of(rig, ctrl);
        const bool in_hand = m >= 0 && ctrl.side != Side::Center &&
                             find_module_type(rig.modules[m].type).traits.picker == PickerPlacement::HandInset;
        PickerButton& b = layout.buttons[c];
        b.control = int(c);
        b.radius = radius_of(ctrl, in_hand);
        const glm::vec3 p(rig.nodes[ctrl.node].rest[3]);
        if (in_hand) {  // seen from above: x to the right, the front (+Z) down
            const int k = ctrl.side == Side::Left ? 1 : 0;
            hands[k].push_back(&b);
            hand_points[k].push_back({p.x, p.z});
        } else if (quad) {  // seen from its left: the head to the right; the far (right) side a little higher
            body.push_back(&b);
            body_points.push_back({p.z, -p.y - (ctrl.side == Side::Right ? 0.06f * rig.height : 0.0f)});
        } else {  // seen from the front: its left on the right, as in the viewport's front view
            body.push_back(&b);
            body_points.push_back({p.x, -p.y});
        }
    }
    const bool has_hands = !hands[0].empty() || !hands[1].empty();
    const float body_h = has_hands ? 250.0f : layout.canvas.y;
    place_group(body, body_points, {0.0f, 0.0f, layout.canvas.x, body_h});
    for (int k = 0; k < 2 && has_hands; ++k) {
        const glm::vec4 rect(k == 0 ? 4.0f : 124.0f, body_h + 4.0f, 112.0f, layout.canvas.y - body_h - 8.0f);
        layout.insets.push_back(rect);
        place_group(hands[k], hand_points[k], rect);
    }
    return layout;
}

int picker_hit(const PickerLayout& layout, glm::vec2 p) {
    int best = -1;
    float best_d = 1e30f;
    for (const PickerButton& b : layout.buttons) {
        const float d = glm::length(p - b.center);
        if (d <= b.radius && d < best_d) {
            best = b.control;
            best_d = d;
        }
    }
    return best;
}

}  // namespace rs
