// Placing a whole-character template on a mesh: scaled to its bounds, then fitted.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

namespace rs {

// Places a whole-character template over the mesh bounds: relative positions scaled by the
// template's measures, from the bounds' ground centre on the mirror plane, i.e.
// (0, min.y, centre.z): X = 0 is the plane mirroring negates across, so pairs are placed as
// exact mirror images and centre widgets on it. Then fits the arms to the mesh width
// (fit_arms.h). Throws InputError for a part template or empty / non-finite bounds.
WidgetSet place_template(const WidgetTemplate& t, const Bounds& bounds);

}  // namespace rs
