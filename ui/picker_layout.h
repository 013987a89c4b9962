// The character picker's body map: one button per control, laid out by anatomy. Each
// control's rest position is projected onto a view of the character (the front for a biped,
// the side for a quadruped, whose right side is set a little behind), fitted into the
// picker's canvas, and the hands are drawn larger in their own insets (seen from above, where
// the fingers spread). Buttons that would overlap are pushed apart, so every control has a
// button that can be clicked. Computed once per rig; pure math, no ImGui.
#pragma once
#include "core/rig/rig.h"

#include <glm/glm.hpp>
#include <vector>

namespace rs {

struct PickerButton {
    int control;
    glm::vec2 center;  // canvas units, origin top-left, y down
    float radius;
};

struct PickerLayout {
    glm::vec2 canvas{240.0f, 330.0f};   // drawing is scaled to the window
    std::vector<PickerButton> buttons;  // one per control
    std::vector<glm::vec4> insets;      // the hand insets' rectangles (x, y, width, height)
};

PickerLayout make_picker_layout(const Rig& rig);

// The control whose button contains the canvas point, -1 if none.
int picker_hit(const PickerLayout& layout, glm::vec2 canvas_point);

}  // namespace rs
