// Placing a whole-character template over a mesh: relative positions times the bounds'
// measures, from the ground centre on the mirror plane, then the anatomy fits.
#include "core/fit/place_template.h"
#include "core/base/input_error.h"
#include "core/fit/fit_arms.h"

#include <cmath>
#include <sstream>

namespace rs {

namespace {

float measure(Measure m, const Bounds& b) {
    const glm::vec3 size = b.size();
    switch (m) {
        case Measure::Height: return size.y;
        case Measure::Width: return size.x;
        case Measure::Length: return size.z;
    }
    return size.y;
}

}  // namespace

glm::vec3 template_scale(const WidgetTemplate& t, const Bounds& bounds) {
    return {measure(t.measure_x, bounds), measure(t.measure_y, bounds), measure(t.measure_z, bounds)};
}

void check_template_scale(const WidgetTemplate& t, const Bounds& bounds) {
    const auto finite = [](const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    const glm::vec3 s = template_scale(t, bounds);
    if (finite(bounds.min) && finite(bounds.max) && s.x > 0.0f && s.y > 0.0f && s.z > 0.0f) return;
    std::ostringstream size;
    size << "(" << bounds.size().x << ", " << bounds.size().y << ", " << bounds.size().z << ")";
    throw InputError("mesh bounds", "size " + size.str() + " is empty or not finite; cannot place template '" +
                                        t.name + "'");
}

WidgetSet place_template(const WidgetTemplate& t, const Bounds& bounds) {
    if (t.kind != "character")
        throw InputError(t.name, "is a part template; attach it under a widget with add_part");
    check_template_scale(t, bounds);
    const glm::vec3 scale = template_scale(t, bounds);
    // X origin 0, not the bounds' centre: mirroring negates X, so pairs placed about X = 0 stay
    // exact mirror images and the first drag does not make the partner jump.
    const glm::vec3 origin(0.0f, bounds.min.y, bounds.center().z);
    WidgetSet set;
    set.widgets.reserve(t.widgets.size());
    for (const WidgetDef& def : t.widgets) set.widgets.push_back({def, origin + def.relative * scale});
    set.rebuild_index();
    fit_arms(set, bounds);
    return set;
}

}  // namespace rs
