#include "render/camera.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace rs {

bool parse_view(const std::string& text, View& view) {
    if (text == "persp") view = View::Persp;
    else if (text == "front") view = View::Front;
    else if (text == "side") view = View::Side;
    else if (text == "top") view = View::Top;
    else return false;
    return true;
}

glm::vec3 Camera::eye() const {
    const glm::vec3 dir(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    return target + distance * dir;
}

glm::mat4 Camera::view_matrix() const {
    // Looking straight down, +Y is no longer a usable up vector: use -Z (the character's back)
    // so the top view shows the front at the bottom of the screen... as Maya and Blender do.
    const glm::vec3 up = std::fabs(std::cos(pitch)) < 1e-4f ? glm::vec3(-std::sin(yaw), 0, -std::cos(yaw)) : glm::vec3(0, 1, 0);
    return glm::lookAt(eye(), target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    const float near_plane = std::max(distance * 0.01f, 1e-4f), far_plane = distance * 100.0f;
    if (ortho) {
        const float half_h = distance * std::tan(fov_y * 0.5f);
        return glm::ortho(-half_h * aspect, half_h * aspect, -half_h, half_h, -far_plane, far_plane);
    }
    return glm::perspective(fov_y, aspect, near_plane, far_plane);
}

glm::vec3 Camera::project(const glm::vec3& world, int width, int height) const {
    const glm::vec4 clip = projection(float(width) / float(height)) * view_matrix() * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * width, (0.5f - ndc.y * 0.5f) * height, ndc.z};
}

Ray Camera::pixel_ray(float x, float y, int width, int height) const {
    const glm::mat4 inv = glm::inverse(projection(float(width) / float(height)) * view_matrix());
    const float nx = 2.0f * x / width - 1.0f, ny = 1.0f - 2.0f * y / height;
    glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    a /= a.w;
    b /= b.w;
    return {glm::vec3(a), glm::normalize(glm::vec3(b - a))};
}

float Camera::pixel_size_at(const glm::vec3& world, int height) const {
    const float depth = ortho ? distance : std::max(glm::dot(world - eye(), glm::normalize(target - eye())), 1e-4f);
    return 2.0f * depth * std::tan(fov_y * 0.5f) / float(height);
}

void Camera::orbit(float dyaw, float dpitch) {
    yaw += dyaw;
    pitch = std::clamp(pitch + dpitch, -1.55f, 1.55f);
    ortho = false;  // orbiting leaves an orthographic view, as in Blender
}

void Camera::pan(float dx, float dy, int height) {
    const glm::mat4 v = view_matrix();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
    const float s = pixel_size_at(target, height);
    target += (-dx * right + dy * up) * s;
}

void Camera::zoom(float factor) { distance = std::clamp(distance * factor, 1e-3f, 1e6f); }

void Camera::frame(const Bounds& bounds) {
    target = bounds.center();
    const float radius = std::max(0.5f * glm::length(bounds.size()), 1e-3f);
    distance = radius / std::sin(fov_y * 0.5f) * 0.9f;
}

void Camera::set_view(View view) {
    ortho = view != View::Persp;
    switch (view) {
        case View::Front: yaw = 0.0f; pitch = 0.0f; break;
        case View::Side: yaw = glm::radians(90.0f); pitch = 0.0f; break;
        case View::Top: yaw = 0.0f; pitch = glm::radians(90.0f); break;
        case View::Persp: yaw = glm::radians(30.0f); pitch = glm::radians(15.0f); break;
    }
}

}  // namespace rs
