#include "ui/widget_selection.h"

#include <algorithm>

namespace rs {

namespace {

bool valid(const WidgetSet& set, int i) { return i >= 0 && i < int(set.size()); }

// The stored list, made to agree with selected_widget (set directly by the list or a check).
std::vector<int>& synced(ViewState& view, const WidgetSet& set) {
    std::vector<int>& s = view.selected_widgets;
    s.erase(std::remove_if(s.begin(), s.end(), [&](int i) { return !valid(set, i); }), s.end());
    if (!valid(set, view.selected_widget)) view.selected_widget = -1;
    if (view.selected_widget < 0) s.clear();
    else if (std::find(s.begin(), s.end(), view.selected_widget) == s.end()) s = {view.selected_widget};
    return s;
}

void make_active(ViewState& view, std::vector<int>& s, int index) {
    s.erase(std::remove(s.begin(), s.end(), index), s.end());
    s.push_back(index);
    view.selected_widget = index;
}

}  // namespace

std::vector<int> selected_widgets(const ViewState& view, const WidgetSet& set) {
    ViewState copy;
    copy.selected_widget = view.selected_widget;
    copy.selected_widgets = view.selected_widgets;
    return synced(copy, set);
}

bool is_widget_selected(const ViewState& view, const WidgetSet& set, int index) {
    const std::vector<int> s = selected_widgets(view, set);
    return std::find(s.begin(), s.end(), index) != s.end();
}

void select_widget(ViewState& view, const WidgetSet& set, int index, SelectMode mode) {
    std::vector<int>& s = synced(view, set);
    if (!valid(set, index)) {
        if (mode == SelectMode::Replace) {
            s.clear();
            view.selected_widget = -1;
        }
        return;
    }
    const bool was = std::find(s.begin(), s.end(), index) != s.end();
    if (mode == SelectMode::Replace) s.clear();
    if (mode == SelectMode::Toggle && was) {
        s.erase(std::remove(s.begin(), s.end(), index), s.end());
        view.selected_widget = s.empty() ? -1 : s.back();
        return;
    }
    make_active(view, s, index);
}

void select_widgets_in_box(ViewState& view, const WidgetSet& set, const Camera& camera, glm::vec2 a, glm::vec2 b,
                           int width, int height, SelectMode mode) {
    const glm::vec2 lo = glm::min(a, b), hi = glm::max(a, b);
    std::vector<int> inside;
    for (size_t i = 0; i < set.size(); ++i) {
        const glm::vec3 p = camera.project(set.widgets[i].position, width, height);
        if (p.z >= -1.0f && p.z <= 1.0f && p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) inside.push_back(int(i));
    }
    if (mode == SelectMode::Replace) select_widget(view, set, -1, SelectMode::Replace);
    for (int i : inside) select_widget(view, set, i, mode == SelectMode::Toggle ? SelectMode::Toggle : SelectMode::Add);
}

}  // namespace rs
