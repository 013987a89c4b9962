// The widget selection of the view (issue #17): click, Shift+click adds, Ctrl+click toggles, a
// box dragged on empty space selects what it encloses. The active widget (ViewState's
// selected_widget: the position fields, Add part's parent) is the last one chosen. Anything
// that sets selected_widget alone (the list, a guide check) makes it the whole selection.
#pragma once
#include "core/document/document.h"
#include "render/camera.h"
#include "ui/view_state.h"

#include <vector>

namespace rs {

// The selected widgets, the active one last; valid indices only.
std::vector<int> selected_widgets(const ViewState& view, const WidgetSet& set);
bool is_widget_selected(const ViewState& view, const WidgetSet& set, int index);

// A click on widget `index` (-1: on nothing; Replace then clears).
void select_widget(ViewState& view, const WidgetSet& set, int index, SelectMode mode);

// The widgets whose centres project inside the window rectangle with corners a and b; Replace
// makes them the selection, Add adds them, Toggle flips each.
void select_widgets_in_box(ViewState& view, const WidgetSet& set, const Camera& camera, glm::vec2 a, glm::vec2 b,
                           int width, int height, SelectMode mode);

}  // namespace rs
