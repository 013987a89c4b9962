// Mouse and keyboard in the 3D viewport: camera navigation (plain buttons and Maya-style
// Alt+buttons), clicking and dragging widgets, and the editor's shortcut keys.
#pragma once
#include "ui/editor.h"

#include <glm/glm.hpp>

namespace rs {

struct ViewportState {
    bool request_save_as = false;  // the panels open the Save As / Open dialogs
    bool request_open = false;
    bool request_quit = false;
};

class ViewportInput {
public:
    // Reads ImGui's IO for this frame (only when no panel wants the mouse or keyboard).
    void update(Editor& editor, ViewportState& state, int width, int height);

private:
    void handle_mouse(Editor& editor, int width, int height);
    void handle_keys(Editor& editor, ViewportState& state);

    enum class Drag { None, Widget, Orbit, Pan, Zoom } drag_ = Drag::None;
    glm::vec2 last_{0.0f};
    glm::vec3 grab_offset_{0.0f}, anchor_{0.0f};
};

}  // namespace rs
