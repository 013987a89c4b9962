// F12 saves the window as drawn to a PNG (the README's screenshots, and GUI tests looking at
// what they did): $RIGSTUDIO_SCREENSHOT, or rigstudio_screenshot.png in the current folder.
#pragma once
#include "core/document/document.h"

namespace rs {

// After ImGui has drawn and before the buffers swap: saves when F12 was pressed this frame.
void save_screenshot_if_asked(Document& doc, int width, int height);

}  // namespace rs
