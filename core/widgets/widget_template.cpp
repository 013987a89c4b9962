// Reading template files: JSON -> WidgetTemplate, then validation (validate_template.cpp) and a
// parents-first ordering. Every problem is one InputError line naming the file and the widget.
#include "core/widgets/widget_template.h"

#include "core/base/input_error.h"
#include "core/base/json_util.h"
#include "core/base/names.h"
#include "core/widgets/validate_template.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace rs {

using nlohmann::json;

namespace {

std::string one_line(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; the rest is the useful part.
std::string json_detail(const std::exception& e) {
    std::string m = e.what();
    if (!m.empty() && m[0] == '[') {
        const size_t end = m.find("] ");
        if (end != std::string::npos) m = m.substr(end + 2);
    }
    return one_line(m);
}

Measure parse_measure(const json& measure, const char* axis, const std::string& file) {
    if (!measure.contains(axis)) return Measure::Height;
    const json& v = measure[axis];
    if (v == "height") return Measure::Height;
    if (v == "width") return Measure::Width;
    if (v == "length") return Measure::Length;
    throw InputError(file, std::string("measure '") + axis + "' is " + one_line(v.dump()) +
                               "; it must be \"height\", \"width\" or \"length\"");
}

// An optional string member; null counts as empty (a root's "parent": null).
std::string string_member(const json& j, const char* key, const std::string& who, const std::string& file) {
    if (!j.contains(key) || j[key].is_null()) return {};
    if (!j[key].is_string()) throw InputError(file, who + ": '" + key + "' must be a string");
    return j[key].get<std::string>();
}

Side side_from_name(const std::string& name) {
    const auto parts = parse_name(name);
    return parts ? parts->side : Side::Center;
}

Side parse_side(const json& j, const WidgetDef& w, const std::string& who, const std::string& file) {
    if (!j.contains("side")) return side_from_name(w.name);  // the name's prefix says it
    const json& v = j["side"];
    if (v == "L") return Side::Left;
    if (v == "R") return Side::Right;
    if (v == "C") return Side::Center;
    throw InputError(file, who + ": 'side' is " + one_line(v.dump()) + "; it must be \"L\", \"R\" or \"C\"");
}

glm::vec3 parse_position(const json& j, const std::string& who, const std::string& file) {
    if (!j.contains("position")) throw InputError(file, who + " has no 'position'");
    const json& p = j["position"];
    if (!p.is_array() || p.size() != 3 || !std::all_of(p.begin(), p.end(), [](const json& c) { return c.is_number(); }))
        throw InputError(file, who + ": 'position' must be an array of three numbers, not " + one_line(p.dump()));
    const glm::vec3 v(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw InputError(file, who + " has a position that is not finite: " + one_line(p.dump()));
    return v;
}

WidgetDef parse_widget(const json& j, size_t i, const std::string& file) {
    const std::string label = "widget #" + std::to_string(i + 1);
    if (!j.is_object()) throw InputError(file, label + " is not an object");
    if (!j.contains("name") || !j["name"].is_string()) throw InputError(file, label + " has no 'name' string");
    WidgetDef w;
    w.name = j["name"].get<std::string>();
    const std::string who = w.name.empty() ? label : "widget '" + w.name + "'";
    static const char* known[] = {"name", "parent", "module", "side", "mirror", "position", "pivot"};
    for (const auto& item : j.items()) {
        // A misspelt key would otherwise be silently ignored and its default used.
        if (std::find(std::begin(known), std::end(known), item.key()) == std::end(known))
            throw InputError(file, who + " has unknown key '" + item.key() + "'");
    }
    w.parent = string_member(j, "parent", who, file);
    w.module = string_member(j, "module", who, file);
    w.mirror = string_member(j, "mirror", who, file);
    w.side = parse_side(j, w, who, file);
    if (j.contains("pivot")) {
        if (!j["pivot"].is_boolean()) throw InputError(file, who + ": 'pivot' must be true or false");
        w.pivot_only = j["pivot"].get<bool>();
    }
    w.relative = parse_position(j, who, file);
    return w;
}

// "modules": {"L_arm": "arm", ...} names each module's type; a module it leaves out (or a file
// without the map) falls back to the module name's last word. An entry no widget uses is a typo.
void assign_module_types(const json& root, WidgetTemplate& t, const std::string& file) {
    std::unordered_map<std::string, std::string> types;
    if (root.contains("modules")) {
        const json& m = root["modules"];
        if (!m.is_object()) throw InputError(file, "'modules' must be an object such as {\"L_arm\": \"arm\"}");
        for (const auto& item : m.items()) {
            if (!item.value().is_string() || item.value().get<std::string>().empty())
                throw InputError(file, "module '" + item.key() + "': its type must be a non-empty string");
            types[item.key()] = item.value().get<std::string>();
        }
    }
    for (WidgetDef& w : t.widgets) {
        const auto it = types.find(w.module);
        w.type = it != types.end() ? it->second : fallback_module_type(w.module);
    }
    for (const auto& [module, type] : types)
        if (std::none_of(t.widgets.begin(), t.widgets.end(), [&](const WidgetDef& w) { return w.module == module; }))
            throw InputError(file, "'modules' names module '" + module + "', which no widget belongs to");
}

// Parents first, otherwise keeping the file's order: each widget is emitted after its ancestors.
// Runs after validation, so every parent exists and there are no cycles.
void order_parents_first(WidgetTemplate& t) {
    std::unordered_map<std::string, size_t> index;
    for (size_t i = 0; i < t.widgets.size(); ++i) index[t.widgets[i].name] = i;
    std::vector<bool> emitted(t.widgets.size(), false);
    std::vector<WidgetDef> ordered;
    ordered.reserve(t.widgets.size());
    for (size_t i = 0; i < t.widgets.size(); ++i) {
        std::vector<size_t> chain;  // i and its not-yet-emitted ancestors, child first
        for (size_t k = i; !emitted[k];) {
            chain.push_back(k);
            emitted[k] = true;
            const auto it = index.find(t.widgets[k].parent);
            if (it == index.end()) break;
            k = it->second;
        }
        for (auto k = chain.rbegin(); k != chain.rend(); ++k) ordered.push_back(t.widgets[*k]);
    }
    t.widgets = std::move(ordered);
}

}  // namespace

int WidgetTemplate::find(const std::string& widget_name) const {
    for (size_t i = 0; i < widgets.size(); ++i)
        if (widgets[i].name == widget_name) return static_cast<int>(i);
    return -1;
}

WidgetTemplate parse_template(const std::string& json_text, const std::string& file) {
    if (json_nesting_depth(json_text) > kMaxJsonDepth)
        throw InputError(file, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    json root;
    try {
        root = json::parse(json_text);
    } catch (const json::exception& e) {
        throw InputError(file, "not valid JSON: " + json_detail(e));
    }
    if (!root.is_object()) throw InputError(file, "the top level must be a JSON object");
    static const char* known[] = {"name", "kind", "description", "measure", "attach", "modules", "widgets"};
    for (const auto& item : root.items())
        if (std::find(std::begin(known), std::end(known), item.key()) == std::end(known))
            throw InputError(file, "unknown top-level key '" + item.key() + "'");

    WidgetTemplate t;
    t.name = string_member(root, "name", "the template", file);
    t.kind = string_member(root, "kind", "the template", file);
    t.description = string_member(root, "description", "the template", file);
    t.attach = string_member(root, "attach", "the template", file);
    if (root.contains("measure")) {
        const json& m = root["measure"];
        if (!m.is_object()) throw InputError(file, "'measure' must be an object such as {\"x\": \"height\"}");
        t.measure_x = parse_measure(m, "x", file);
        t.measure_y = parse_measure(m, "y", file);
        t.measure_z = parse_measure(m, "z", file);
    }
    if (!root.contains("widgets") || !root["widgets"].is_array())
        throw InputError(file, "'widgets' must be an array");
    const json& widgets = root["widgets"];
    for (size_t i = 0; i < widgets.size(); ++i) t.widgets.push_back(parse_widget(widgets[i], i, file));
    assign_module_types(root, t, file);

    validate_template(t, file);
    order_parents_first(t);
    return t;
}

WidgetTemplate load_template(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the template file");
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "cannot read the template file");
    return parse_template(text.str(), path);
}

std::string template_dir() {
    const char* env = std::getenv("RIGSTUDIO_ASSETS");
    const std::string assets = (env && *env) ? env : RIGSTUDIO_ASSET_DIR;
    return assets + "/templates";
}

std::string template_path(const std::string& name) { return template_dir() + "/" + name + ".json"; }

std::vector<std::string> list_part_templates() {
    std::vector<std::string> parts;
    for (const std::string& name : list_templates()) {
        try {
            if (load_template(template_path(name)).kind == "part") parts.push_back(name);
        } catch (const InputError&) {
        }
    }
    return parts;
}

std::string fallback_module_type(const std::string& module) {
    const size_t us = module.find_last_of('_');
    return us == std::string::npos ? module : module.substr(us + 1);
}

std::vector<std::string> list_templates() {
    namespace fs = std::filesystem;
    std::vector<std::string> names;
    std::error_code ec;
    for (fs::directory_iterator it(template_dir(), ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file() && it->path().extension() == ".json") names.push_back(it->path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace rs
