// Quitting with unsaved changes asks first (issue #17, item 7), as users expect even with the
// autosave: Ctrl+Q, File > Quit or the window's close button open "Unsaved changes" with Save
// and quit, Quit without saving (also Ctrl+Q again) and Cancel (also Escape). Nothing unsaved:
// it quits at once.
#pragma once
#include "core/document/document.h"
#include "ui/view_state.h"

namespace rs {

// Once a frame, after the panels: true when the app should quit now. `close_requested` is the
// window's close button.
bool quit_prompt(Document& doc, ViewState& view, bool close_requested);

}  // namespace rs
