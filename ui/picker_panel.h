// The character picker window (as in the paper's GUI): the body map of picker_layout.h drawn
// with one button per control, coloured by side as in the viewport (left blue, right red,
// centre yellow), the selection white. Click selects, Shift+click adds, Ctrl+click toggles,
// a click on the background clears.
#pragma once
#include "ui/editor.h"

namespace rs {

void draw_picker(Editor& editor, bool* open);

}  // namespace rs
