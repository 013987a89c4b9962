#include "ui/control_picking.h"

#include "render/rig_drawing.h"

#include <limits>

namespace rs {

namespace {

float point_segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? glm::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

}  // namespace

float screen_distance(const std::vector<glm::vec3>& segments, const Camera& camera, glm::vec2 pixel, int width, int height) {
    float best = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i + 1 < segments.size(); i += 2) {
        const glm::vec3 a = camera.project(segments[i], width, height), b = camera.project(segments[i + 1], width, height);
        if (a.z < -1.0f || b.z < -1.0f || a.z > 1.0f || b.z > 1.0f) continue;  // behind the eye or clipped
        best = std::min(best, point_segment_distance(pixel, glm::vec2(a), glm::vec2(b)));
    }
    return best;
}

int pick_control(const Rig& rig, const RigState& state, const Camera& camera, glm::vec2 pixel, int width, int height,
                 float max_pixels, const std::vector<ControlLook>* looks) {
    int best = -1;
    float best_distance = max_pixels;
    std::vector<glm::vec3> segments;
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        if (looks && c < looks->size() && (*looks)[c] == ControlLook::Hidden) continue;
        segments.clear();
        control_curve_segments(rig.controls[c], state.world[rig.controls[c].node], segments);
        const float d = screen_distance(segments, camera, pixel, width, height);
        if (d <= best_distance) {  // ties go to the later (usually smaller, inner) control
            best = int(c);
            best_distance = d;
        }
    }
    return best;
}

}  // namespace rs
