#include "core/widgets/widgets_file.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/base/json_util.h"

namespace rs {

std::string widgets_to_json(const WidgetSet& set, const std::string& template_name) {
    json widgets = json::array();
    for (const Widget& w : set.widgets)
        widgets.push_back({{"name", w.def.name}, {"parent", w.def.parent}, {"side", side_name(w.def.side)},
                           {"module", w.def.module}, {"type", w.def.type}, {"pivot", w.def.pivot_only}, {"position", vec3_json(w.position)}});
    return json({{"template", template_name}, {"widgets", widgets}}).dump(2) + "\n";
}

void save_widgets_file(const WidgetSet& set, const std::string& template_name, const std::string& path) {
    write_file_atomic(path, widgets_to_json(set, template_name));
}

void apply_widgets_file(WidgetSet& set, const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.is_object() || !j.contains("widgets") || !j["widgets"].is_array())
        throw InputError(path, "not a widgets file (no \"widgets\" array)");
    // Validate everything before changing anything, so a bad file leaves the widgets as they were.
    std::vector<std::pair<int, glm::vec3>> moves;
    const json& list = j["widgets"];
    for (size_t i = 0; i < list.size(); ++i) {
        const JsonPlace place{path, "widget " + std::to_string(i)};
        const std::string name = json_string(list[i], "name", place);
        const int index = set.find(name);
        if (index < 0) throw InputError(path, "widget '" + name + "' is not in the template");
        moves.emplace_back(index, read_vec3(json_member(list[i], "position", place), path, "widget '" + name + "' position"));
    }
    for (const auto& [index, p] : moves) set.widgets[index].position = p;
}

}  // namespace rs
