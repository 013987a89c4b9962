// Attaching a single-part template (an arm, a tail, ...) under a widget of a scene.
//
// A part is authored for the centre and the left; its positions are offsets from the widget it
// attaches under. Under a left parent every part widget becomes left, under a right parent
// right with the offsets mirrored (X negated), under a centre parent C_ stays C_ and L_ stays
// L_. With mirroring on, each new side widget also gets a partner at its exact mirror image,
// so the scene keeps the invariant live mirroring maintains.
#include "core/widgets/add_part.h"
#include "core/base/input_error.h"
#include "core/base/names.h"
#include "core/widgets/validate_template.h"
#include "core/widgets/widget_set.h"

#include <cctype>
#include <unordered_set>

namespace rs {

namespace {

std::string with_tag(const std::string& part, const std::string& tag) { return tag.empty() ? part : tag + "_" + part; }

// "L_shoulder_wdg" on side R with tag "extra" -> "R_extra_shoulder_wdg".
std::string renamed(const std::string& name, Side side, const std::string& tag) {
    return make_name(side, with_tag(parse_name(name)->part, tag), NodeKind::Widget);
}

// Modules are "SIDE_type" (validated): "L_arm" -> "R_extra_arm".
std::string renamed_module(const std::string& module, Side side, const std::string& tag) {
    return std::string(side_name(side)) + "_" + with_tag(module.substr(2), tag);
}

void check_tag(const std::string& tag, const std::string& who) {
    for (char c : tag)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            throw InputError(who, "tag '" + tag + "' must be letters and digits only");
}

Side opposite(Side s) { return s == Side::Left ? Side::Right : s == Side::Right ? Side::Left : Side::Center; }

// The part's widgets on their resolved sides, positioned from the attach widget.
std::vector<Widget> primaries(const WidgetSet& set, const WidgetTemplate& part, int attach, const std::string& tag,
                              const Bounds& bounds) {
    const Widget& parent = set.widgets[attach];
    const Side parent_side = parent.def.side;
    const glm::vec3 scale = template_scale(part, bounds);
    std::vector<Widget> out;
    for (const WidgetDef& def : part.widgets) {
        Widget w{def, {}};
        w.def.side = parent_side == Side::Center ? def.side : parent_side;
        w.def.name = renamed(def.name, w.def.side, tag);
        w.def.module = renamed_module(def.module, w.def.side, tag);
        w.def.mirror.clear();
        // Loaded templates list parents first; a hand-made one might not.
        const int p = def.parent.empty() ? -1 : part.find(def.parent);
        if (!def.parent.empty() && (p < 0 || p >= static_cast<int>(out.size())))
            throw InputError("part '" + part.name + "'", "widget '" + def.name + "' comes before its parent '" +
                                                             def.parent + "'");
        w.def.parent = p < 0 ? parent.def.name : out[p].def.name;
        glm::vec3 offset = def.relative * scale;
        if (parent_side == Side::Right) offset = mirror_point(offset);
        w.position = parent.position + offset;
        if (w.def.side == Side::Center && set.mirror.centre_on_plane) w.position.x = 0.0f;
        out.push_back(w);
    }
    return out;
}

// Mirror partners for the side widgets, or none if the attach widget is on a side and has no
// partner to hang them under.
std::vector<Widget> partners(const WidgetSet& set, std::vector<Widget>& added, int attach) {
    std::vector<Widget> out;
    const Widget& parent = set.widgets[attach];
    const int parent_partner = set.mirror_of(attach);
    if (!set.mirror.enabled || (parent.def.side != Side::Center && parent_partner < 0)) return out;
    for (Widget& w : added) {
        if (w.def.side == Side::Center) continue;
        Widget m = w;
        m.def.name = mirror_name(w.def.name);
        m.def.side = opposite(w.def.side);
        m.def.module = mirror_name(w.def.module);
        m.def.mirror = w.def.name;
        m.def.parent = w.def.parent == parent.def.name && parent_partner >= 0 ? set.widgets[parent_partner].def.name
                                                                              : mirror_name(w.def.parent);
        m.position = mirror_point(w.position);
        w.def.mirror = m.def.name;
        out.push_back(m);
    }
    return out;
}

}  // namespace

void add_part(WidgetSet& set, const WidgetTemplate& part, const std::string& parent, const std::string& tag,
              const Bounds& bounds) {
    const std::string who = "part '" + part.name + "'";
    if (part.kind != "part") throw InputError(who, "is a character template; place it with place_template");
    validate_template(part, who);  // the renaming below relies on valid names and modules
    check_tag(tag, who);
    const int attach = set.find(parent);
    if (attach < 0) throw InputError(who, "parent widget '" + parent + "' does not exist");
    check_template_scale(part, bounds);

    std::vector<Widget> added = primaries(set, part, attach, tag, bounds);
    const std::vector<Widget> mirrored = partners(set, added, attach);
    added.insert(added.end(), mirrored.begin(), mirrored.end());

    // All or nothing: check every name before touching the set.
    std::unordered_set<std::string> fresh;
    for (const Widget& w : added)
        if (set.find(w.def.name) >= 0 || !fresh.insert(w.def.name).second)
            throw InputError(who, "widget '" + w.def.name + "' already exists; add the part with another tag");
    set.widgets.insert(set.widgets.end(), added.begin(), added.end());
    set.rebuild_index();
}

}  // namespace rs
