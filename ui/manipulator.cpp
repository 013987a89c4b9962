#include "ui/manipulator.h"

#include "core/pose/control_space.h"
#include "ui/control_picking.h"

#include <cmath>

namespace rs {

namespace {

constexpr float kHandlePixels = 90.0f;  // handle length on screen
constexpr float kPickPixels = 9.0f;

const glm::vec4 kAxisColors[4] = {{0.95f, 0.25f, 0.25f, 1}, {0.35f, 0.9f, 0.3f, 1}, {0.3f, 0.5f, 1.0f, 1}, {0.9f, 0.9f, 0.9f, 1}};
const glm::vec4 kHot{1.0f, 0.9f, 0.1f, 1.0f};

void ring(std::vector<glm::vec3>& out, const glm::vec3& o, const glm::vec3& axis, float r) {
    const glm::vec3 u = glm::normalize(glm::abs(axis.x) < 0.9f ? glm::cross(axis, glm::vec3(1, 0, 0)) : glm::cross(axis, glm::vec3(0, 1, 0)));
    const glm::vec3 v = glm::cross(axis, u);
    const int n = 48;
    for (int i = 0; i < n; ++i) {
        const float a0 = 2.0f * float(M_PI) * i / n, a1 = 2.0f * float(M_PI) * (i + 1) / n;
        out.push_back(o + r * (std::cos(a0) * u + std::sin(a0) * v));
        out.push_back(o + r * (std::cos(a1) * u + std::sin(a1) * v));
    }
}

glm::vec3 toward_eye(const Camera& camera, const glm::vec3& p) { return glm::normalize(camera.eye() - p); }

}  // namespace

ManipulatorMode Manipulator::shown_mode(const Document& doc) const {
    if (!doc.rig_mode() || doc.active_control() < 0 || mode == ManipulatorMode::Select) return ManipulatorMode::Select;
    const RigControl& c = doc.rig()->controls[doc.active_control()];
    if (mode == ManipulatorMode::Translate) return c.translate ? mode : c.rotate ? ManipulatorMode::Rotate : ManipulatorMode::Select;
    return c.rotate ? mode : c.translate ? ManipulatorMode::Translate : ManipulatorMode::Select;
}

glm::vec3 Manipulator::origin(const Document& doc) const {
    return glm::vec3(doc.rig_state().world[doc.rig()->controls[doc.active_control()].node][3]);
}

glm::mat3 Manipulator::axes(const Document& doc) const {
    if (space == ManipulatorSpace::World) return glm::mat3(1.0f);
    const glm::mat4& w = doc.rig_state().world[doc.rig()->controls[doc.active_control()].node];
    return glm::mat3(glm::normalize(glm::vec3(w[0])), glm::normalize(glm::vec3(w[1])), glm::normalize(glm::vec3(w[2])));
}

glm::vec3 Manipulator::world_axis(const Document& doc, const Camera& camera, int axis) const {
    return axis < 3 ? axes(doc)[axis] : toward_eye(camera, origin(doc));
}

std::vector<Manipulator::Handle> Manipulator::handles(const Document& doc, const Camera& camera, int height) const {
    const ManipulatorMode m = shown_mode(doc);
    if (m == ManipulatorMode::Select) return {};
    const glm::vec3 o = origin(doc);
    const float len = kHandlePixels * camera.pixel_size_at(o, height);
    const glm::mat3 a = axes(doc);
    std::vector<Handle> out(4);
    for (int k = 0; k < 4; ++k) out[k].axis = k;
    if (m == ManipulatorMode::Translate) {
        const glm::vec3 view = toward_eye(camera, o);
        for (int k = 0; k < 3; ++k) {  // a shaft and an arrow head
            const glm::vec3 tip = o + a[k] * len;
            const glm::vec3 side = glm::normalize(glm::cross(a[k], view) + glm::vec3(1e-6f)) * (0.07f * len);
            out[k].segments = {o, tip, tip, tip - a[k] * (0.2f * len) + side, tip, tip - a[k] * (0.2f * len) - side};
        }
        // The centre square, facing the camera: moves in the view plane.
        const glm::vec3 u = glm::normalize(glm::cross(view, glm::vec3(0, 1, 0)) + glm::vec3(1e-6f)) * (0.1f * len);
        const glm::vec3 v = glm::cross(view, glm::normalize(u)) * (0.1f * len);
        const glm::vec3 c[4] = {o - u - v, o + u - v, o + u + v, o - u + v};
        for (int i = 0; i < 4; ++i) out[3].segments.insert(out[3].segments.end(), {c[i], c[(i + 1) % 4]});
    } else {
        for (int k = 0; k < 3; ++k) ring(out[k].segments, o, a[k], len * 0.8f);
        ring(out[3].segments, o, toward_eye(camera, o), len * 0.95f);
    }
    return out;
}

void Manipulator::overlay(const Document& doc, const Camera& camera, int height, std::vector<OverlayLine>& out) const {
    out.clear();
    for (const Handle& h : handles(doc, camera, height)) {
        const bool hot = h.axis == (dragging() ? axis_ : hot_axis);
        for (size_t i = 0; i + 1 < h.segments.size(); i += 2) out.push_back({h.segments[i], h.segments[i + 1], hot ? kHot : kAxisColors[h.axis]});
    }
}

int Manipulator::hit(const Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height) const {
    int best = -1;
    float best_d = kPickPixels;
    for (const Handle& h : handles(doc, camera, height)) {
        const float d = screen_distance(h.segments, camera, pixel, width, height);
        if (d <= best_d) {
            best = h.axis;
            best_d = d;
        }
    }
    return best;
}

// The parameter s of the point o + s a on the drag axis nearest the cursor's ray
// (closest points of two lines, a and d unit: s = (b (d.w) - a.w) / (1 - b^2), w = o - r0).
float Manipulator::axis_param(const Camera& camera, glm::vec2 pixel, int width, int height) const {
    const Ray ray = camera.pixel_ray(pixel.x, pixel.y, width, height);
    const glm::vec3 w = drag_origin_ - ray.origin;
    const float b = glm::dot(drag_axis_, ray.direction), den = 1.0f - b * b;
    if (den < 1e-4f) return start_param_;  // the axis points at the eye: no sensible motion
    return (b * glm::dot(ray.direction, w) - glm::dot(drag_axis_, w)) / den;
}

glm::vec3 Manipulator::plane_point(const Camera& camera, glm::vec2 pixel, int width, int height) const {
    const Ray ray = camera.pixel_ray(pixel.x, pixel.y, width, height);
    const glm::vec3 n = toward_eye(camera, drag_origin_);
    const float den = glm::dot(n, ray.direction);
    if (std::fabs(den) < 1e-6f) return start_point_;
    return ray.origin + ray.direction * (glm::dot(n, drag_origin_ - ray.origin) / den);
}

// The cursor's angle about the handle centre on screen, counter-clockwise with y up.
float Manipulator::screen_angle(const Camera& camera, glm::vec2 pixel, int width, int height) const {
    const glm::vec3 c = camera.project(drag_origin_, width, height);
    return std::atan2(-(pixel.y - c.y), pixel.x - c.x);
}

bool Manipulator::begin_drag(Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height) {
    const int axis = hit(doc, camera, pixel, width, height);
    if (axis < 0) return false;
    axis_ = axis;
    drag_mode_ = shown_mode(doc);
    drag_origin_ = origin(doc);
    drag_axis_ = world_axis(doc, camera, axis);
    start_param_ = axis_param(camera, pixel, width, height);
    start_point_ = plane_point(camera, pixel, width, height);
    last_angle_ = screen_angle(camera, pixel, width, height);
    turned_ = 0.0f;
    starts_.clear();
    const Rig& rig = *doc.rig();
    for (int c : doc.control_selection())
        starts_.push_back({c, doc.pose().channels[c], control_space_rotation(rig, doc.pose(), doc.rig_state(), c)});
    doc.begin_pose_edit();
    return true;
}

void Manipulator::drag(Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height) {
    if (!dragging()) return;
    const Rig& rig = *doc.rig();
    RigPose next = doc.pose();
    if (drag_mode_ == ManipulatorMode::Translate) {
        const glm::vec3 delta = axis_ < 3 ? drag_axis_ * (axis_param(camera, pixel, width, height) - start_param_)
                                          : plane_point(camera, pixel, width, height) - start_point_;
        for (const Start& s : starts_)
            if (rig.controls[s.control].translate) next.channels[s.control].translate = translate_by(s.space, s.channels.translate, delta);
    } else {
        // Accumulate the turn frame to frame so it can pass half a turn; a positive turn about an
        // axis pointing at the eye is counter-clockwise on screen.
        const float angle = screen_angle(camera, pixel, width, height);
        float step = angle - last_angle_;
        step -= 2.0f * float(M_PI) * std::round(step / (2.0f * float(M_PI)));
        last_angle_ = angle;
        turned_ += step;
        const float sign = glm::dot(drag_axis_, toward_eye(camera, drag_origin_)) >= 0.0f ? 1.0f : -1.0f;
        const float degrees = glm::degrees(turned_) * sign;
        for (const Start& s : starts_)
            if (rig.controls[s.control].rotate)
                next.channels[s.control].rotate = rotate_by(s.space, rig.controls[s.control], s.channels.rotate, drag_axis_, degrees);
    }
    doc.edit_pose(next);
}

void Manipulator::end_drag(Document& doc) {
    if (!dragging()) return;
    axis_ = -1;
    doc.end_pose_edit();
}

}  // namespace rs
