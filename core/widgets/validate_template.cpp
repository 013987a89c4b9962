// Template validation: every rule a template must follow before a rig can be built from it.
// Checked in an order where each rule may rely on the earlier ones (names before parents,
// parents before cycles, cycles before mirror pairs).
#include "core/widgets/validate_template.h"
#include "core/base/input_error.h"
#include "core/base/names.h"
#include "core/widgets/widget_template.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace rs {

namespace {

using Index = std::unordered_map<std::string, size_t>;

std::string q(const std::string& name) { return "'" + name + "'"; }
std::string widget(const std::string& name) { return "widget " + q(name); }

std::string str(const glm::vec3& v) {
    std::ostringstream s;
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

void check_header(const WidgetTemplate& t, const std::string& file) {
    if (t.name.empty()) throw InputError(file, "the template has no 'name'");
    if (t.kind != "character" && t.kind != "part")
        throw InputError(file, "'kind' is '" + t.kind + "'; it must be \"character\" or \"part\"");
    if (t.widgets.empty()) throw InputError(file, "the template has no widgets");
}

// Names: non-empty, unique, in the naming scheme with the _wdg suffix, side matching the prefix.
Index check_names(const WidgetTemplate& t, const std::string& file) {
    Index index;
    for (size_t i = 0; i < t.widgets.size(); ++i) {
        const WidgetDef& w = t.widgets[i];
        if (w.name.empty()) throw InputError(file, "widget #" + std::to_string(i + 1) + " has an empty name");
        const auto parts = parse_name(w.name);
        if (!parts || parts->kind != NodeKind::Widget)
            throw InputError(file, widget(w.name) + " does not follow the naming scheme SIDE_part_wdg (SIDE is L, R or C)");
        if (parts->side != w.side)
            throw InputError(file, widget(w.name) + " has side " + side_name(w.side) + " but its name says " +
                                       side_name(parts->side));
        if (!index.emplace(w.name, i).second) throw InputError(file, widget(w.name) + " is defined twice");
    }
    return index;
}

// Modules are "SIDE_type" (e.g. "L_arm") on the widget's own side.
void check_modules(const WidgetTemplate& t, const std::string& file) {
    for (const WidgetDef& w : t.widgets) {
        if (w.module.empty()) throw InputError(file, widget(w.name) + " has no 'module'");
        const std::string prefix = std::string(side_name(w.side)) + "_";
        if (w.module.size() <= prefix.size() || w.module.compare(0, prefix.size(), prefix) != 0)
            throw InputError(file, widget(w.name) + " has module " + q(w.module) + "; it must start with " + q(prefix) +
                                       " (the widget's side) and name a module type");
    }
}

void check_parents(const WidgetTemplate& t, const Index& index, const std::string& file) {
    std::vector<std::string> roots;
    for (const WidgetDef& w : t.widgets) {
        if (w.parent.empty()) {
            roots.push_back(w.name);
        } else if (w.parent == w.name) {
            throw InputError(file, widget(w.name) + " is its own parent (a cycle)");
        } else if (!index.count(w.parent)) {
            throw InputError(file, widget(w.name) + " has parent " + q(w.parent) + ", which does not exist");
        }
    }
    if (t.kind != "character") return;
    if (roots.empty()) throw InputError(file, "no root widget (one without a parent); a character template has exactly one");
    if (roots.size() > 1)
        throw InputError(file, widget(roots[1]) + " is a second root besides " + q(roots[0]) +
                                   "; a character template has exactly one root");
}

// Walking up from each widget must reach a root within n steps; otherwise report the loop.
void check_cycles(const WidgetTemplate& t, const Index& index, const std::string& file) {
    for (size_t start = 0; start < t.widgets.size(); ++start) {
        std::vector<size_t> path;
        std::vector<bool> seen(t.widgets.size(), false);
        for (size_t k = start;;) {
            if (seen[k]) {
                std::string loop = t.widgets[k].name;
                auto it = std::find(path.begin(), path.end(), k);
                for (++it; it != path.end(); ++it) loop += " -> " + t.widgets[*it].name;
                loop += " -> " + t.widgets[k].name;
                throw InputError(file, widget(t.widgets[k].name) + " is in a parent cycle: " + loop);
            }
            seen[k] = true;
            path.push_back(k);
            if (t.widgets[k].parent.empty()) break;
            k = index.at(t.widgets[k].parent);
        }
    }
}

// A joint on top of its parent makes a zero-length bone with no direction.
void check_positions(const WidgetTemplate& t, const Index& index, const std::string& file) {
    for (const WidgetDef& w : t.widgets) {
        const glm::vec3& p = w.relative;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw InputError(file, widget(w.name) + " has a position that is not finite");
        if (w.pivot_only) continue;
        // Part roots are relative to the widget they attach under, i.e. to the origin.
        const glm::vec3 parent = w.parent.empty() ? glm::vec3(0.0f) : t.widgets[index.at(w.parent)].relative;
        const bool has_parent = !w.parent.empty() || t.kind == "part";
        if (has_parent && glm::length(p - parent) < 1e-5f)
            throw InputError(file, widget(w.name) + " sits on its parent " +
                                       q(w.parent.empty() ? std::string("attach point") : w.parent) + " at " + str(p));
    }
}

void check_pair(const WidgetTemplate& t, const Index& index, const WidgetDef& w, const std::string& file) {
    if (w.mirror.empty()) throw InputError(file, widget(w.name) + " has no mirror partner");
    if (w.mirror != mirror_name(w.name))
        throw InputError(file, widget(w.name) + " has mirror " + q(w.mirror) + "; its partner must be " + q(mirror_name(w.name)));
    const auto it = index.find(w.mirror);
    if (it == index.end()) throw InputError(file, widget(w.name) + " has mirror " + q(w.mirror) + ", which does not exist");
    const WidgetDef& m = t.widgets[it->second];
    if (m.mirror != w.name)
        throw InputError(file, widget(w.name) + " has mirror " + q(m.name) + ", but " + q(m.name) + " names " +
                                   q(m.mirror) + " as its mirror (partners must name each other)");
    // Exact: the JSON holds the same decimal with the sign flipped, and float negation is exact.
    if (m.relative != glm::vec3(-w.relative.x, w.relative.y, w.relative.z))
        throw InputError(file, "mirror partners " + q(w.name) + " " + str(w.relative) + " and " + q(m.name) + " " +
                                   str(m.relative) + " are not at mirror-image positions (X negated)");
    if (m.parent != mirror_name(w.parent))
        throw InputError(file, "mirror partners " + q(w.name) + " and " + q(m.name) + " have parents " + q(w.parent) +
                                   " and " + q(m.parent) + ", which are not mirror images");
    if (m.module != mirror_name(w.module))
        throw InputError(file, "mirror partners " + q(w.name) + " and " + q(m.name) + " have modules " + q(w.module) +
                                   " and " + q(m.module) + ", which are not mirror images");
    if (m.type != w.type)
        throw InputError(file, "mirror partners " + q(w.name) + " and " + q(m.name) + " have module types " + q(w.type) +
                                   " and " + q(m.type));
    if (m.pivot_only != w.pivot_only)
        throw InputError(file, "mirror partners " + q(w.name) + " and " + q(m.name) + " disagree on 'pivot'");
}

// Whole characters list both sides: pairs must be exact mirror images, centres on the plane.
void check_character_sides(const WidgetTemplate& t, const Index& index, const std::string& file) {
    for (const WidgetDef& w : t.widgets) {
        if (w.side != Side::Center) {
            check_pair(t, index, w, file);
        } else if (!w.mirror.empty()) {
            throw InputError(file, "centre " + widget(w.name) + " names a mirror partner " + q(w.mirror));
        } else if (w.relative.x != 0.0f) {
            throw InputError(file, "centre " + widget(w.name) + " is off the centre line at " + str(w.relative) +
                                       " (x must be 0)");
        }
    }
}

// Parts list the centre and left; right partners are generated when the part is attached.
void check_part_sides(const WidgetTemplate& t, const std::string& file) {
    for (const WidgetDef& w : t.widgets) {
        if (w.side == Side::Right)
            throw InputError(file, widget(w.name) + " is a right-side widget; part templates list only C_ and L_ "
                                                    "widgets (right partners are generated)");
        if (!w.mirror.empty())
            throw InputError(file, widget(w.name) + " names a mirror partner; in a part template partners are generated");
    }
}

}  // namespace

void validate_template(const WidgetTemplate& t, const std::string& file) {
    check_header(t, file);
    const Index index = check_names(t, file);
    check_modules(t, file);
    check_parents(t, index, file);
    check_cycles(t, index, file);
    check_positions(t, index, file);
    if (t.kind == "character")
        check_character_sides(t, index, file);
    else
        check_part_sides(t, file);
}

}  // namespace rs
