// Editing widgets in groups, as in Rigify's and mGear's guides: a widget with the widgets below
// it, several selected widgets moved together, a part (the fingers of a hand, a tail, the ears)
// removed. Mirrored partners follow every one of these when live mirroring is on.
#pragma once
#include "core/widgets/widget_set.h"

#include <glm/glm.hpp>

#include <vector>

namespace rs {

// `index` and every widget below it (children, grandchildren...), parents before children.
std::vector<int> widget_subtree(const WidgetSet& set, int index);

// What a group move of `selected` moves: each selected widget, and with `with_children` every
// widget below one; with mirroring on, a right widget whose left partner is in the group is left
// out (the left drives it, so a pair moves once; a right widget alone drives its partner as in
// WidgetSet::move). Sorted, without repeats.
std::vector<int> widgets_to_move(const WidgetSet& set, const std::vector<int>& selected, bool with_children);

// Sets every widget of `moving` to its position in `start` plus `delta` (through WidgetSet::move,
// so partners follow and centre widgets stay on the plane). `start` is the set before the drag,
// with the same widgets as `set`.
void move_widgets(WidgetSet& set, const WidgetSet& start, const std::vector<int>& moving, const glm::vec3& delta);

// Sets every widget of `moving` to `transform` applied to its position in `start`: a turn about
// a parent widget (T(p) R T(-p)) or a chain scaled from it (T(p) S T(-p)). Partners follow and
// centre widgets stay on the plane, as in move_widgets.
void transform_widgets(WidgetSet& set, const WidgetSet& start, const std::vector<int>& moving, const glm::mat4& transform);

// Removes each selected widget with everything below it and, with mirroring on, its partner's
// subtree. Returns the removed widgets' names. Leaves the set's index rebuilt.
std::vector<std::string> remove_widgets(WidgetSet& set, const std::vector<int>& selected);

}  // namespace rs
