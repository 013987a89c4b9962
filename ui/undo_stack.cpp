#include "ui/undo_stack.h"

namespace rs {

bool same_widgets(const WidgetSet& a, const WidgetSet& b) {
    if (a.size() != b.size() || a.mirror.enabled != b.mirror.enabled ||
        a.mirror.centre_on_plane != b.mirror.centre_on_plane)
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a.widgets[i].def.name != b.widgets[i].def.name || a.widgets[i].position != b.widgets[i].position)
            return false;
    return true;
}

void UndoStack::push(const WidgetSet& before, const WidgetSet& after) {
    if (same_widgets(before, after)) return;
    undo_.push_back({before, after});
    redo_.clear();
}

bool UndoStack::undo(WidgetSet& current) {
    if (undo_.empty()) return false;
    current = undo_.back().before;
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    return true;
}

bool UndoStack::redo(WidgetSet& current) {
    if (redo_.empty()) return false;
    current = redo_.back().after;
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    return true;
}

void UndoStack::clear() {
    undo_.clear();
    redo_.clear();
}

}  // namespace rs
