// Group edits of widgets. Widgets are stored parents first, so a subtree is found in one pass:
// a widget is below `index` when its parent is.
#include "core/widgets/widget_groups.h"

#include <algorithm>
#include <unordered_set>

namespace rs {

namespace {

bool in_range(const WidgetSet& set, int i) { return i >= 0 && i < int(set.size()); }

// Every widget below any of `roots` (roots included), in storage order.
std::vector<int> subtrees(const WidgetSet& set, const std::vector<int>& roots) {
    std::unordered_set<std::string> inside;
    for (int r : roots)
        if (in_range(set, r)) inside.insert(set.widgets[r].def.name);
    std::vector<int> out;
    for (size_t i = 0; i < set.size(); ++i) {
        const WidgetDef& d = set.widgets[i].def;
        if (inside.count(d.name) || inside.count(d.parent)) {
            inside.insert(d.name);
            out.push_back(int(i));
        }
    }
    return out;
}

}  // namespace

std::vector<int> widget_subtree(const WidgetSet& set, int index) { return subtrees(set, {index}); }

std::vector<int> widgets_to_move(const WidgetSet& set, const std::vector<int>& selected, bool with_children) {
    std::vector<int> out = with_children ? subtrees(set, selected) : selected;
    out.erase(std::remove_if(out.begin(), out.end(), [&](int i) { return !in_range(set, i); }), out.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    if (!set.mirror.enabled) return out;
    // A right widget whose left partner also moves is set by it (the left drives).
    std::vector<int> kept;
    for (int i : out) {
        const int partner = set.mirror_of(i);
        const bool driven = set.widgets[i].def.side == Side::Right && partner >= 0 &&
                            std::binary_search(out.begin(), out.end(), partner);
        if (!driven) kept.push_back(i);
    }
    return kept;
}

void move_widgets(WidgetSet& set, const WidgetSet& start, const std::vector<int>& moving, const glm::vec3& delta) {
    if (start.size() != set.size()) return;
    for (int i : moving)
        if (in_range(set, i)) set.move(i, start.widgets[i].position + delta);
}

void transform_widgets(WidgetSet& set, const WidgetSet& start, const std::vector<int>& moving, const glm::mat4& transform) {
    if (start.size() != set.size()) return;
    for (int i : moving)
        if (in_range(set, i)) set.move(i, glm::vec3(transform * glm::vec4(start.widgets[i].position, 1.0f)));
}

std::vector<std::string> remove_widgets(WidgetSet& set, const std::vector<int>& selected) {
    std::vector<int> roots = selected;
    if (set.mirror.enabled)
        for (int i : selected)
            if (set.mirror_of(i) >= 0) roots.push_back(set.mirror_of(i));
    const std::vector<int> doomed = subtrees(set, roots);
    std::vector<std::string> names;
    std::unordered_set<int> gone(doomed.begin(), doomed.end());
    std::vector<Widget> kept;
    for (size_t i = 0; i < set.size(); ++i) {
        if (gone.count(int(i))) names.push_back(set.widgets[i].def.name);
        else kept.push_back(set.widgets[i]);
    }
    // A partner left behind (mirroring off removed one side only) keeps its partner's name:
    // mirror_of finds nothing, and Add part can bring the other side back under that name.
    set.widgets = std::move(kept);
    set.rebuild_index();
    return names;
}

}  // namespace rs
