// Picking and dragging widgets in screen space.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"
#include "render/camera.h"

#include <optional>
#include <vector>

namespace rs {

// Every widget whose projected sphere (at least `min_pixels` in radius, so small ones stay
// clickable) contains a window pixel, in the order clicks offer them: joints before pivots (a
// foot's heel and bank pivots sit on the paw's joint in a side view), then nearest the eye.
std::vector<int> widgets_under(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera, glm::vec2 pixel,
                               int width, int height, float min_pixels = 7.0f);

// The first of widgets_under, or -1 if none.
int pick_widget(const WidgetSet& widgets, const Bounds& bounds, const Camera& camera, glm::vec2 pixel, int width,
                int height, float min_pixels = 7.0f);

// Repeated clicks on one spot go through what is under it: the widget after `current` in
// `under` (wrapping), or the first when `current` is not there.
int next_under(const std::vector<int>& under, int current);

// Where a widget dragged to `pixel` goes: on the plane through `anchor` facing the camera
// (the widget keeps its depth), or with `snap_to_mesh`, halfway between the front and back
// surface hits of the mesh under the cursor (falling back to the plane when the ray misses).
glm::vec3 drag_position(const Mesh& mesh, const Camera& camera, const glm::vec3& anchor, glm::vec2 pixel, int width,
                        int height, bool snap_to_mesh);

}  // namespace rs
