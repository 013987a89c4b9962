// Undo and redo of widget edits. Each step stores the whole widget set before and after
// (a few hundred widgets: small), which makes every step exact and every kind of edit
// (moves, mirror-now, added parts) undoable the same way.
#pragma once
#include "core/widgets/widget_set.h"

#include <vector>

namespace rs {

class UndoStack {
public:
    void push(const WidgetSet& before, const WidgetSet& after);  // no-op when nothing changed
    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    bool undo(WidgetSet& current);  // restores the state before the last step
    bool redo(WidgetSet& current);
    void clear();

private:
    struct Step {
        WidgetSet before, after;
    };
    std::vector<Step> undo_, redo_;
};

bool same_widgets(const WidgetSet& a, const WidgetSet& b);  // names, parents and exact positions

}  // namespace rs
