// The translate (W) and rotate (E) manipulators on the active control: per-axis handles in
// the control's local axes or the world's, a centre square that moves in the view plane, and
// a view ring that turns about the view axis. Handles keep a constant size on screen and are
// drawn over everything. A drag changes the channels of every selected control live; the
// document groups the drag into one undo step.
#pragma once
#include "render/scene_renderer.h"
#include "core/document/document.h"

#include <optional>
#include <vector>

namespace rs {

enum class ManipulatorMode { Select, Translate, Rotate };  // Q, W, E
enum class ManipulatorSpace { Local, World };

class Manipulator {
public:
    ManipulatorMode mode = ManipulatorMode::Rotate;
    ManipulatorSpace space = ManipulatorSpace::Local;

    struct Handle {
        int axis;  // 0, 1, 2; 3 for the view plane (translate) or the view ring (rotate)
        std::vector<glm::vec3> segments;  // empty for an arrow pointing at the eye (hidden, not pickable)
    };
    // The mode shown for the active control: a control that only rotates shows the rotate
    // handles in translate mode, and the other way round; Select (or a switch) shows none.
    ManipulatorMode shown_mode(const Document& doc) const;
    std::vector<Handle> handles(const Document& doc, const Camera& camera, int height) const;
    void overlay(const Document& doc, const Camera& camera, int height, std::vector<OverlayLine>& out) const;
    // The handle under a pixel, or -1. Inside the centre square the square wins over the arrows
    // that start under it; an arrow nearly along the view axis is hidden and never picked.
    int hit(const Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height) const;
    // A point to grab each handle by (world): 70% along an arrow, the centre, a point on a ring.
    glm::vec3 grab_point(const Document& doc, const Camera& camera, int height, int axis) const;

    bool begin_drag(Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height);
    void drag(Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height);
    void end_drag(Document& doc);
    bool dragging() const { return axis_ >= 0; }
    int hot_axis = -1;  // under the cursor (highlighted)

private:
    glm::vec3 origin(const Document& doc) const;
    glm::mat3 axes(const Document& doc) const;  // columns: the handle axes, unit length
    glm::vec3 world_axis(const Document& doc, const Camera& camera, int axis) const;
    bool arrow_visible(const Document& doc, const Camera& camera, int axis) const;
    std::optional<float> axis_param(const Camera& camera, glm::vec2 pixel, int width, int height) const;
    glm::vec3 plane_point(const Camera& camera, glm::vec2 pixel, int width, int height) const;
    float screen_angle(const Camera& camera, glm::vec2 pixel, int width, int height) const;

    struct Start {
        int control;
        ControlChannels channels;
        glm::quat space;
    };
    int axis_ = -1;
    ManipulatorMode drag_mode_ = ManipulatorMode::Select;
    glm::vec3 drag_origin_{0.0f}, drag_axis_{0.0f}, start_point_{0.0f};
    glm::vec2 axis_screen_{0.0f}, origin_screen_{0.0f};  // the drag axis on screen: per metre, and its origin
    float start_len_ = 1.0f, start_param_ = 0.0f, last_param_ = 0.0f, last_angle_ = 0.0f, turned_ = 0.0f;
    std::vector<Start> starts_;
};

}  // namespace rs
