// Undo and redo as whole-state snapshots: each step stores the state before and after. The
// widgets (a few hundred) and a pose (a few hundred channels) are small, which makes every step
// exact and every kind of edit (drags, mirror-now, added parts, pose library) undoable the
// same way. One history for the widgets and one for the pose of the built rig.
#pragma once
#include "core/fit/fit_report.h"
#include "core/rig/rig.h"
#include "core/widgets/widget_set.h"

#include <vector>

namespace rs {

bool same_widgets(const WidgetSet& a, const WidgetSet& b);  // names, exact positions and locks
bool same_pose(const RigPose& a, const RigPose& b);         // exact channels and attributes

// The widgets with the fit's report, so that undoing an Auto-fit brings its confidence back too.
struct WidgetsState {
    WidgetSet widgets;
    FitReport fit;
};

inline bool same_state(const WidgetsState& a, const WidgetsState& b) {
    return same_widgets(a.widgets, b.widgets) && a.fit.confidence == b.fit.confidence;
}
inline bool same_state(const RigPose& a, const RigPose& b) { return same_pose(a, b); }

template <class State>
class History {
public:
    bool push(const State& before, const State& after) {  // no-op (false) when nothing changed
        if (same_state(before, after)) return false;
        undo_.push_back({before, after});
        redo_.clear();
        return true;
    }
    void clear_redo() { redo_.clear(); }
    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    bool undo(State& current) { return step(undo_, redo_, current, &Step::before); }  // the state before the last step
    bool redo(State& current) { return step(redo_, undo_, current, &Step::after); }
    void clear() {
        undo_.clear();
        redo_.clear();
    }

private:
    struct Step {
        State before, after;
    };
    static bool step(std::vector<Step>& from, std::vector<Step>& to, State& current, State Step::*which) {
        if (from.empty()) return false;
        current = from.back().*which;
        to.push_back(std::move(from.back()));
        from.pop_back();
        return true;
    }
    std::vector<Step> undo_, redo_;
};

using UndoStack = History<WidgetsState>;
using PoseHistory = History<RigPose>;

}  // namespace rs
