// The widget panel's group tools (issue #17): whether a drag carries the widgets below the
// dragged one, how many widgets are selected, and removing them (with what hangs below them).
#pragma once
#include "core/document/document.h"
#include "ui/view_state.h"

namespace rs {

void draw_widget_group_tools(Document& doc, ViewState& view);

}  // namespace rs
