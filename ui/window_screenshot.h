// F12 saves the window as drawn to a PNG (the README's screenshots, and GUI tests looking at
// what they did), panels included.
#pragma once
#include "core/document/document.h"
#include "render/offscreen.h"

namespace rs {

// The window's back buffer as drawn this frame (call before swapping), rows top to bottom, opaque.
Image read_window_pixels(int width, int height);

// After ImGui has drawn and before the buffers swap, when F12 was pressed this frame: saves
// the frame to $RIGSTUDIO_SCREENSHOT followed by N.png, N counting from 1 (default:
// rigstudio_screenshotN.png in the current folder), logs "screenshot PATH" and says so in the
// status bar.
void save_screenshot_if_asked(Document& doc, int width, int height);

}  // namespace rs
