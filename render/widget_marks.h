// What the fit tells the user in the viewport: an amber ring around each widget the fit is
// least sure of ("look here first"), and, in the Markers mode, the markers as green diamonds
// with a cross, which no widget looks like. Drawn as lines facing the camera, over the widgets.
#pragma once
#include "render/camera.h"
#include "render/line_batch.h"

#include <glm/glm.hpp>
#include <vector>

namespace rs {

namespace mark_colors {
inline constexpr glm::vec4 low_confidence{1.00f, 0.62f, 0.05f, 1.0f};  // amber
inline constexpr glm::vec4 marker{0.15f, 0.95f, 0.45f, 1.0f};          // green
inline constexpr glm::vec4 marker_active{1.00f, 1.00f, 1.00f, 1.0f};   // the marker being dragged
}  // namespace mark_colors

struct WidgetMarks {
    std::vector<glm::vec3> low_confidence;  // widget positions to ring
    std::vector<glm::vec3> markers;         // marker positions (Markers mode)
    int active_marker = -1;
};

// Adds the marks to `batch`; `radius` is a widget's radius (widget_radius), the rings are 2.2
// times it, drawn three lines thick so they read at any zoom.
void add_widget_marks(LineBatch& batch, const WidgetMarks& marks, const Camera& camera, float radius);

}  // namespace rs
