// Lowering T-pose arms to the mesh width.
//
// Relative to the shoulder s, a widget at d = (dx, dy) rotated down by angle a (about +Z by -a,
// taking +X toward -Y) is at
//     x(a) = s.x + dx cos a + dy sin a,   y(a) = s.y - dx sin a + dy cos a.
// The arm's reach max_i x_i(a) falls as a grows from 0 (each x_i = s.x + r_i cos(a - phi_i)
// with the arm roughly horizontal, phi_i near 0), so the angle that brings the reach to the
// target is found by bisection on [0, kMaxAngle].
#include "core/fit/fit_arms.h"

#include "core/base/names.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

constexpr float kMaxAngle = 1.4835298f;  // 85 degrees: never past hanging straight down

glm::vec3 rotate_down(const glm::vec3& p, const glm::vec3& pivot, float a) {
    const glm::vec3 d = p - pivot;
    const float c = std::cos(a), s = std::sin(a);
    return pivot + glm::vec3(d.x * c + d.y * s, -d.x * s + d.y * c, d.z);
}

// Indices of the widgets under `root` (not root itself); relies on parents-before-children.
std::vector<int> descendants(const WidgetSet& set, int root) {
    std::vector<bool> under(set.size(), false);
    under[root] = true;
    std::vector<int> out;
    for (size_t i = root + 1; i < set.size(); ++i) {
        const int p = set.find(set.widgets[i].def.parent);
        if (p >= 0 && under[p]) {
            under[i] = true;
            out.push_back(static_cast<int>(i));
        }
    }
    return out;
}

float reach(const WidgetSet& set, const std::vector<int>& arm, const glm::vec3& pivot, float a) {
    float x = pivot.x;
    for (int i : arm) x = std::max(x, rotate_down(set.widgets[i].position, pivot, a).x);
    return x;
}

// If the arm below `shoulder` reaches past `half_width`, rotates it so its reach is `target`;
// returns the angle.
float fit_arm(WidgetSet& set, int shoulder, float half_width, float target) {
    const std::vector<int> arm = descendants(set, shoulder);
    const glm::vec3 pivot = set.widgets[shoulder].position;
    if (arm.empty() || reach(set, arm, pivot, 0.0f) <= half_width) return 0.0f;
    // The shoulder itself near the edge: hang the arm as low as allowed. Otherwise bisect,
    // keeping reach(hi) <= target, so the reach ends just inside the target.
    float angle = kMaxAngle;
    if (reach(set, arm, pivot, kMaxAngle) <= target) {
        float lo = 0.0f, hi = kMaxAngle;
        for (int it = 0; it < 40; ++it) {
            const float mid = 0.5f * (lo + hi);
            (reach(set, arm, pivot, mid) > target ? lo : hi) = mid;
        }
        angle = hi;
    }
    for (int i : arm) {
        set.widgets[i].position = rotate_down(set.widgets[i].position, pivot, angle);
        const int partner = set.mirror_of(i);
        if (partner >= 0) set.widgets[partner].position = mirror_point(set.widgets[i].position);
    }
    return angle;
}

bool is_left_clavicle(const WidgetDef& w) {
    const auto parts = parse_name(w.name);
    const std::string key = "clavicle";
    return parts && parts->side == Side::Left && parts->part.size() >= key.size() &&
           parts->part.compare(parts->part.size() - key.size(), key.size(), key) == 0;
}

}  // namespace

float fit_arms(WidgetSet& set, const Bounds& bounds) {
    const float half_width = 0.5f * bounds.size().x;
    if (!(half_width > 0.0f)) return 0.0f;
    float largest = 0.0f;
    for (size_t c = 0; c < set.size(); ++c) {
        if (!is_left_clavicle(set.widgets[c].def)) continue;
        for (size_t s = c + 1; s < set.size(); ++s)
            if (set.widgets[s].def.parent == set.widgets[c].def.name)
                largest = std::max(largest, fit_arm(set, static_cast<int>(s), half_width, kArmReachFraction * half_width));
    }
    return largest;
}

}  // namespace rs
