// The Dear ImGui panels: thin functions over the editor's state that issue its commands.
#pragma once
#include "ui/editor.h"
#include "ui/viewport_input.h"

namespace rs {

inline constexpr float kPanelWidth = 310.0f;  // the widget panel on the left

void draw_main_menu(Editor& editor, ViewportState& state);
void draw_widget_panel(Editor& editor, const ViewportState& state);  // widgets, or the rig (outliner, picker)
void draw_status_bar(const Editor& editor);
void draw_file_dialogs(Editor& editor, ViewportState& state);

}  // namespace rs
