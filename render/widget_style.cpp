#include "render/widget_style.h"

#include <algorithm>

namespace rs {

float widget_radius(const Bounds& bounds, const WidgetDef& def) {
    const glm::vec3 s = bounds.size();
    const float size = std::max({s.x, s.y, s.z, 1e-6f});
    return size * (def.pivot_only ? 0.008f : 0.011f);
}

glm::vec4 widget_color(const WidgetSet& set, int index, int selected) { return widget_color(set, index, index == selected); }

glm::vec4 widget_color(const WidgetSet& set, int index, bool selected) {
    if (selected) return widget_colors::selected;
    const Widget& w = set.widgets[index];
    // The right side is drawn as "mirrored" only while it actually follows the left.
    if (w.def.side == Side::Right && set.mirror.enabled) return widget_colors::mirrored;
    return widget_colors::editable;
}

}  // namespace rs
