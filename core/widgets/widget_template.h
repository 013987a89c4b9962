// A widget template: guide spheres (one per joint or pivot) with parents, modules, sides and
// mirror partners, and default positions relative to the character's bounds. Data in
// assets/templates/*.json; see assets/templates/README.md for the format.
#pragma once
#include "core/base/names.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace rs {

// How a template's relative positions scale to the character. Each axis of a relative position
// is multiplied by one measure of the mesh bounds.
enum class Measure { Height, Width, Length };  // bounds size along Y, X, Z

struct WidgetDef {
    std::string name;    // e.g. "L_elbow_wdg" (see core/base/names.h)
    std::string parent;  // empty for the template's root
    std::string module;  // the rig module it belongs to, e.g. "L_arm"
    std::string type;    // that module's type, e.g. "arm" (the template's "modules" map names it)
    std::string mirror;  // partner's name for L_/R_ widgets, empty for centre widgets
    Side side = Side::Center;
    bool pivot_only = false;  // a foot pivot (heel, bank): a guide but not a joint
    // Position relative to the bounds: x across (from the centre line), y up (from the
    // ground), z forward (from the centre), each multiplied by the template's measure.
    glm::vec3 relative{0.0f};
};

struct WidgetTemplate {
    std::string name;         // "biped", "quadruped", "arm", ...
    std::string kind;         // "character" (whole body) or "part" (attached to a parent widget)
    std::string description;
    std::string attach;       // part templates: the widget it usually goes under, e.g. "C_chest_wdg"
    Measure measure_x = Measure::Height, measure_y = Measure::Height, measure_z = Measure::Height;
    // Parents come before children. Character templates: positions from the ground centre, one
    // root. Part templates: positions relative to the widget the part is attached under, roots
    // have an empty parent, only C_ and L_ widgets (right partners are generated on attach).
    std::vector<WidgetDef> widgets;

    int find(const std::string& widget_name) const;  // index or -1
};

// Loads and validates a template file; throws InputError naming the file and the problem.
// The widgets are returned parents-first (the file may list them in any order).
WidgetTemplate load_template(const std::string& path);
WidgetTemplate parse_template(const std::string& json_text, const std::string& file_for_errors);

// The directory holding the bundled templates ($RIGSTUDIO_ASSETS/templates when that variable
// is set, else the source tree's assets/templates), and the path of a template by name.
std::string template_dir();
std::string template_path(const std::string& name);
std::vector<std::string> list_templates();  // names of every bundled template file, sorted
// The bundled templates of kind "part" (what Add part offers), sorted; files that do not load
// are left out (the template tests report them).
std::vector<std::string> list_part_templates();

// The module type of a file that does not name it (a template module missing from its
// "modules" map, a project or widgets file written before types were stored): the module
// name's last word, "L_extra_arm" -> "arm". Only loaders call it, once per widget.
std::string fallback_module_type(const std::string& module);

}  // namespace rs
