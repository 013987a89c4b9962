// An orbit camera (target, distance, yaw, pitch) with perspective or orthographic views.
// Pure math: no GL here, so tests can project points exactly as the renderer does.
#pragma once
#include "core/geom/ray.h"
#include "core/mesh/mesh.h"

#include <glm/glm.hpp>
#include <string>

namespace rs {

enum class View { Persp, Front, Side, Top };
bool parse_view(const std::string& text, View& view);  // "front", "side", "top", "persp"

struct Camera {
    glm::vec3 target{0.0f, 1.0f, 0.0f};
    float distance = 4.0f;
    float yaw = 0.0f;    // radians about +Y; 0 looks at the character's front (camera on +Z)
    float pitch = 0.0f;  // radians; positive looks down from above
    float fov_y = glm::radians(35.0f);
    bool ortho = false;  // front/side/top views are orthographic, as in every DCC

    glm::vec3 eye() const;
    glm::mat4 view_matrix() const;
    glm::mat4 projection(float aspect) const;

    // Window pixel coordinates (origin top-left, y down) of a world point; z is NDC depth.
    glm::vec3 project(const glm::vec3& world, int width, int height) const;
    // The ray through a window pixel (origin top-left).
    Ray pixel_ray(float x, float y, int width, int height) const;
    // World length of one pixel at the target's depth (for sizes and drags).
    float pixel_size_at(const glm::vec3& world, int height) const;

    void orbit(float dyaw, float dpitch);
    void pan(float dx_pixels, float dy_pixels, int height);
    void zoom(float factor);  // <1 moves closer

    // Fits the bounds in view (keeps the view direction).
    void frame(const Bounds& bounds);
    void set_view(View view);  // front (+Z), side (the character's left, +X), top, persp
};

}  // namespace rs
