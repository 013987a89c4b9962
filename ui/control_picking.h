// Picking control curves and manipulator handles in screen space: the nearest drawn segment
// within a few pixels of the cursor. Controls are drawn over the body, so they are picked over
// it too: a control inside the mesh stays clickable.
#pragma once
#include "core/rig/rig.h"
#include "render/camera.h"
#include "render/rig_drawing.h"

#include <vector>

namespace rs {

// Pixel distance from `pixel` to the projection of segments (pairs of end points); segments
// behind the eye are ignored. Infinity when none is visible.
float screen_distance(const std::vector<glm::vec3>& segments, const Camera& camera, glm::vec2 pixel, int width, int height);

// The control whose curve passes nearest `pixel`, within `max_pixels`; -1 if none. Controls
// whose `looks` entry is Hidden are not drawn, so not picked either.
int pick_control(const Rig& rig, const RigState& state, const Camera& camera, glm::vec2 pixel, int width, int height,
                 float max_pixels = 8.0f, const std::vector<ControlLook>* looks = nullptr);

}  // namespace rs
