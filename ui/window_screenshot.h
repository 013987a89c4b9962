// Screenshots of the app's window for GUI tests and the README: with test hooks on, F12 saves
// the frame just drawn (panels included) as PNG.
#pragma once
#include "core/document/document.h"
#include "render/offscreen.h"

namespace rs {

// The window's back buffer as drawn this frame (call before swapping), rows top to bottom.
Image read_window_pixels(int width, int height);

// On F12: saves the frame to $RIGSTUDIO_SCREENSHOT followed by N.png, N counting from 1
// (default: "screenshot" in the autosave's folder), and logs "screenshot PATH".
void save_screenshot_on_key(Document& doc, int width, int height);

}  // namespace rs
