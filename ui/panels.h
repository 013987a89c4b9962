// The Dear ImGui panels: thin functions over the document's state that issue its commands,
// with the view's own state beside it.
#pragma once
#include "core/document/document.h"
#include "ui/view_state.h"

namespace rs {

inline constexpr float kPanelWidth = 310.0f;  // the widget panel on the left

void draw_main_menu(Document& doc, ViewState& view);
void draw_widget_panel(Document& doc, ViewState& view);  // widgets, or the rig (outliner, picker)
void draw_status_bar(const Document& doc);
void draw_file_dialogs(Document& doc, ViewState& view);

}  // namespace rs
