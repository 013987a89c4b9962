#include "ui/manipulator.h"

#include "core/pose/control_space.h"
#include "ui/control_picking.h"

#include <algorithm>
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

// The view plane's normal: the camera's forward axis. Not the direction to the eye, which in an
// orthographic view tilts the plane for any point off the view axis (the drag then slid in depth).
glm::vec3 view_forward(const Camera& camera) { return glm::normalize(camera.target - camera.eye()); }

// The camera's right and up axes in the world (rows of the view matrix).
void view_axes(const Camera& camera, glm::vec3& right, glm::vec3& up) {
    const glm::mat4 v = camera.view_matrix();
    right = glm::vec3(v[0][0], v[1][0], v[2][0]);
    up = glm::vec3(v[0][1], v[1][1], v[2][1]);
}

// An arrow within this angle's sine of the view direction is seen end on: a short stub whose
// screen direction is meaningless, so it is hidden (as Maya and Blender do).
constexpr float kMinArrowSine = 0.3f;  // 27 of 90 px: its grab point clears the centre square
constexpr float kSquareHalf = 0.1f;  // the centre square's half size, in handle lengths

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
    return axis < 3 ? axes(doc)[axis] : -view_forward(camera);
}

bool Manipulator::arrow_visible(const Document& doc, const Camera& camera, int axis) const {
    // The line of sight: the view axis in an orthographic view, the ray to the eye in perspective.
    const glm::vec3 sight = camera.ortho ? -view_forward(camera) : toward_eye(camera, origin(doc));
    const float along = glm::dot(axes(doc)[axis], sight);
    return std::sqrt(std::max(0.0f, 1.0f - along * along)) >= kMinArrowSine;
}

glm::vec3 Manipulator::grab_point(const Document& doc, const Camera& camera, int height, int axis) const {
    const glm::vec3 o = origin(doc);
    if (shown_mode(doc) == ManipulatorMode::Translate)
        return axis == 3 ? o : o + axes(doc)[axis] * (0.7f * kHandlePixels * camera.pixel_size_at(o, height));
    const auto h = handles(doc, camera, height);
    return h.size() == 4 ? h[axis].segments[0] : o;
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
            if (!arrow_visible(doc, camera, k)) continue;
            const glm::vec3 tip = o + a[k] * len;
            const glm::vec3 side = glm::normalize(glm::cross(a[k], view) + glm::vec3(1e-6f)) * (0.07f * len);
            out[k].segments = {o, tip, tip, tip - a[k] * (0.2f * len) + side, tip, tip - a[k] * (0.2f * len) - side};
        }
        // The centre square, facing the camera (square on screen in every view, top included).
        glm::vec3 u, v;
        view_axes(camera, u, v);
        u *= kSquareHalf * len;
        v *= kSquareHalf * len;
        const glm::vec3 c[4] = {o - u - v, o + u - v, o + u + v, o - u + v};
        for (int i = 0; i < 4; ++i) out[3].segments.insert(out[3].segments.end(), {c[i], c[(i + 1) % 4]});
    } else {
        for (int k = 0; k < 3; ++k) ring(out[k].segments, o, a[k], len * 0.8f);
        ring(out[3].segments, o, -view_forward(camera), len * 0.95f);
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
    if (shown_mode(doc) == ManipulatorMode::Translate) {  // the square covers the arrows' roots
        const glm::vec2 d = glm::abs(pixel - glm::vec2(camera.project(origin(doc), width, height)));
        if (std::max(d.x, d.y) <= kSquareHalf * kHandlePixels + 2.0f) return 3;
    }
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

// The arrow moves by the cursor's motion projected on the arrow's screen line: the cursor is
// projected on that line (P'), and the control goes to the point o + s a of the axis under P'
// (the closest point of the axis to P''s ray: s = (b (d.w) - a.w) / (1 - b^2), w = o - r0,
// a and d unit, b = a.d). In an orthographic view s is linear in the pixels; in perspective
// the axis point stays exactly under P'. None when that point is behind the eye or past the
// axis's vanishing point, where the caller keeps the last value (never a jump).
std::optional<float> Manipulator::axis_param(const Camera& camera, glm::vec2 pixel, int width, int height) const {
    const float per_metre2 = glm::dot(axis_screen_, axis_screen_);
    if (!(per_metre2 * start_len_ * start_len_ >= 1.0f)) return std::nullopt;  // under a pixel per handle: end on
    const glm::vec2 on_line = origin_screen_ + axis_screen_ * (glm::dot(pixel - origin_screen_, axis_screen_) / per_metre2);
    const Ray ray = camera.pixel_ray(on_line.x, on_line.y, width, height);
    const glm::vec3 w = drag_origin_ - ray.origin;
    const float b = glm::dot(drag_axis_, ray.direction), den = 1.0f - b * b;
    if (den < 1e-6f) return std::nullopt;
    const float s = (b * glm::dot(ray.direction, w) - glm::dot(drag_axis_, w)) / den;
    const glm::vec3 p = drag_origin_ + s * drag_axis_;
    if (!std::isfinite(s) || std::fabs(s) > 10.0f * camera.distance) return std::nullopt;
    if (!camera.ortho && glm::dot(p - camera.eye(), view_forward(camera)) < 0.02f * camera.distance) return std::nullopt;
    return s;
}

glm::vec3 Manipulator::plane_point(const Camera& camera, glm::vec2 pixel, int width, int height) const {
    const Ray ray = camera.pixel_ray(pixel.x, pixel.y, width, height);
    const glm::vec3 n = view_forward(camera);  // at the control's depth, exactly under the cursor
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
    origin_screen_ = glm::vec2(camera.project(drag_origin_, width, height));
    start_len_ = kHandlePixels * camera.pixel_size_at(drag_origin_, height);
    axis_screen_ = (glm::vec2(camera.project(drag_origin_ + drag_axis_ * start_len_, width, height)) - origin_screen_) / start_len_;
    start_param_ = last_param_ = axis_param(camera, pixel, width, height).value_or(0.0f);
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
        if (axis_ < 3) last_param_ = axis_param(camera, pixel, width, height).value_or(last_param_);
        const glm::vec3 delta = axis_ < 3 ? drag_axis_ * (last_param_ - start_param_)
                                          : plane_point(camera, pixel, width, height) - start_point_;
        if (!std::isfinite(delta.x) || !std::isfinite(delta.y) || !std::isfinite(delta.z)) return;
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
