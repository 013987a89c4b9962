// Mouse and keyboard in the 3D viewport: camera navigation (plain buttons and Maya-style
// Alt+buttons), clicking and dragging widgets, picking controls and dragging the manipulators
// in rig mode, and the editor's shortcut keys.
#pragma once
#include "ui/editor.h"
#include "ui/manipulator.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace rs {

struct ViewportState {
    bool request_save_as = false;  // the panels open the Save As / Open dialogs
    bool request_open = false;
    bool request_quit = false;
    std::optional<std::string> request_save_pose;  // a name: the app renders the thumbnail and saves
    bool request_import_pose = false, request_export_pose = false;
    bool show_picker = true;
};

class ViewportInput {
public:
    Manipulator manipulator;  // in rig mode, on the active control

    // Reads ImGui's IO for this frame (only when no panel wants the mouse or keyboard).
    void update(Editor& editor, ViewportState& state, int width, int height);

private:
    void handle_mouse(Editor& editor, int width, int height);
    void handle_keys(Editor& editor, ViewportState& state);
    void handle_rig_keys(Editor& editor);
    void click_rig(Editor& editor, glm::vec2 mouse, int width, int height);
    void set_mode(Editor& editor, ManipulatorMode mode);

    enum class Drag { None, Widget, Manipulator, Orbit, Pan, Zoom } drag_ = Drag::None;
    glm::vec2 last_{0.0f};
    glm::vec3 grab_offset_{0.0f}, anchor_{0.0f};
};

}  // namespace rs
