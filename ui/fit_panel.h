// The fitting part of the widget panel, its Edit menu items and keys, and the marks it asks the
// viewport to draw: Auto-fit, Fit chain, the Markers mode, the locks (widgets the user placed)
// and the fit's confidence (the least sure widgets, clickable, and amber rings in the view).
#pragma once
#include "core/document/document.h"
#include "render/widget_marks.h"
#include "ui/view_state.h"

namespace rs {

void draw_fit_panel(Document& doc, ViewState& view);
void draw_fit_menu_items(Document& doc, ViewState& view);  // in the Edit menu, widget mode
// Ctrl+F Auto-fit, Ctrl+Shift+F Fit chain, Ctrl+L Markers; in the Markers mode Enter applies
// and Escape cancels. True when a key was used.
bool handle_fit_keys(Document& doc, ViewState& view);
// Amber rings on the low-confidence widgets (when shown), and the markers in their mode.
WidgetMarks fit_marks(const Document& doc, const ViewState& view);

}  // namespace rs
