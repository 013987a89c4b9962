// The translate (W) and rotate (E) manipulators on the active control: per-axis handles in
// the control's local axes or the world's, a centre square that moves in the view plane, and
// a view ring that turns about the view axis. Handles keep a constant size on screen and are
// drawn over everything. A drag changes the channels of every selected control live; the
// document groups the drag into one undo step.
#pragma once
#include "render/scene_renderer.h"
#include "core/document/document.h"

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
        std::vector<glm::vec3> segments;
    };
    // The mode shown for the active control: a control that only rotates shows the rotate
    // handles in translate mode, and the other way round; Select (or a switch) shows none.
    ManipulatorMode shown_mode(const Document& doc) const;
    std::vector<Handle> handles(const Document& doc, const Camera& camera, int height) const;
    void overlay(const Document& doc, const Camera& camera, int height, std::vector<OverlayLine>& out) const;
    int hit(const Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height) const;  // handle axis or -1

    bool begin_drag(Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height);
    void drag(Document& doc, const Camera& camera, glm::vec2 pixel, int width, int height);
    void end_drag(Document& doc);
    bool dragging() const { return axis_ >= 0; }
    int hot_axis = -1;  // under the cursor (highlighted)

private:
    glm::vec3 origin(const Document& doc) const;
    glm::mat3 axes(const Document& doc) const;  // columns: the handle axes, unit length
    glm::vec3 world_axis(const Document& doc, const Camera& camera, int axis) const;
    float axis_param(const Camera& camera, glm::vec2 pixel, int width, int height) const;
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
    float start_param_ = 0.0f, last_angle_ = 0.0f, turned_ = 0.0f;
    std::vector<Start> starts_;
};

}  // namespace rs
