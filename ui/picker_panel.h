// The character picker (as in the paper's GUI): the body map of picker_layout.h drawn
// with one button per control, coloured by side as in the viewport (left blue, right red,
// centre yellow), the selection white. Click selects, Shift+click adds, Ctrl+click toggles,
// a click on the background clears. Drawn into the current window, filling its space; the
// layout is made once per rig and kept in the view.
#pragma once
#include "core/document/document.h"
#include "ui/view_state.h"

namespace rs {

void draw_picker(Document& doc, ViewState& view);

}  // namespace rs
