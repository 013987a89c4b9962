// Placed widgets with live mirroring. The left side drives: a pair is kept as exact mirror
// images (X negated, which is exact in floating point), centre widgets on the plane X = 0.
#include "core/widgets/widget_set.h"

#include <cmath>

namespace rs {

namespace {
bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

glm::vec3 mirror_point(const glm::vec3& p) { return {-p.x, p.y, p.z}; }

int WidgetSet::find(const std::string& name) const {
    const auto it = index_.find(name);
    if (it != index_.end() && it->second < static_cast<int>(widgets.size()) && widgets[it->second].def.name == name)
        return it->second;
    // The index is stale or the name absent: `widgets` is public, so fall back to a scan.
    for (size_t i = 0; i < widgets.size(); ++i)
        if (widgets[i].def.name == name) return static_cast<int>(i);
    return -1;
}

int WidgetSet::mirror_of(int index) const {
    if (index < 0 || index >= static_cast<int>(widgets.size())) return -1;
    const std::string& partner = widgets[index].def.mirror;
    return partner.empty() ? -1 : find(partner);
}

void WidgetSet::move(int index, const glm::vec3& position) {
    if (index < 0 || index >= static_cast<int>(widgets.size()) || !finite(position)) return;
    Widget& w = widgets[index];
    w.position = position;
    if (w.def.side == Side::Center) {
        if (mirror.centre_on_plane) w.position.x = 0.0f;
        return;
    }
    if (!mirror.enabled) return;
    // A right widget dragged to p means its left driver is at mirror(p), whose mirror is p
    // again: both cases come down to setting the partner to the mirror image.
    const int partner = mirror_of(index);
    if (partner >= 0) widgets[partner].position = mirror_point(position);
}

void WidgetSet::mirror_now(Side from) {
    if (from == Side::Center) return;
    for (size_t i = 0; i < widgets.size(); ++i) {
        if (widgets[i].def.side != from) continue;
        const int partner = mirror_of(static_cast<int>(i));
        if (partner >= 0) widgets[partner].position = mirror_point(widgets[i].position);
    }
}

void WidgetSet::rebuild_index() {
    index_.clear();
    for (size_t i = 0; i < widgets.size(); ++i) index_[widgets[i].def.name] = static_cast<int>(i);
}

}  // namespace rs
