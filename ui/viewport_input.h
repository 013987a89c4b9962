// Mouse and keyboard in the 3D viewport: camera navigation (plain buttons and Maya-style
// Alt+buttons), clicking and dragging widgets, picking controls and dragging the manipulators
// in rig mode, and the app's shortcut keys.
#pragma once
#include "core/document/document.h"
#include "ui/manipulator.h"
#include "ui/view_state.h"
#include "ui/widget_transform.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rs {

// Orbiting: a third of a degree per pixel, 30 degrees for a 100 px drag (it was 46).
inline constexpr float kOrbitRadiansPerPixel = 0.3f * 3.14159265f / 180.0f;

class ViewportInput {
public:
    Manipulator manipulator;  // in rig mode, on the active control

    // Reads ImGui's IO for this frame (only when no panel wants the mouse or keyboard).
    void update(Document& doc, ViewState& view, int width, int height);

private:
    void handle_mouse(Document& doc, ViewState& view, int width, int height);
    void handle_keys(Document& doc, ViewState& view);
    void handle_rig_keys(Document& doc);
    void click_widgets(Document& doc, ViewState& view, glm::vec2 mouse, int width, int height);
    void finish_box(Document& doc, ViewState& view, glm::vec2 mouse, int width, int height);
    void draw_box() const;
    void show_hover_name(const Document& doc, const ViewState& view, glm::vec2 mouse, int width, int height) const;  // the selection box, over everything
    void click_rig(Document& doc, const ViewState& view, const Camera& camera, glm::vec2 mouse, int width, int height);
    void set_mode(Document& doc, ManipulatorMode mode);

    enum class Drag { None, Widget, Box, Manipulator, Orbit, Pan, Zoom } drag_ = Drag::None;
    glm::vec2 last_{0.0f}, box_start_{0.0f}, last_click_{-100.0f};
    SelectMode box_mode_ = SelectMode::Replace;
    bool shift_at_click_ = false;
    std::vector<int> moving_;  // the widgets a widget drag moves
    WidgetTransform transform_;  // R / S on the widget selection
    int width_ = 1, height_ = 1;
    glm::vec3 grab_offset_{0.0f}, anchor_{0.0f};
};

}  // namespace rs
