#include "core/project/project.h"

#include "core/base/atomic_write.h"
#include "core/base/base64.h"
#include "core/base/input_error.h"
#include "core/base/json_util.h"
#include "core/project/project_upgrade.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace rs {

namespace {

// 2: a hind leg's hockSpring defaults to 100% (project_upgrade.h).
constexpr int kFormatVersion = 2;

Side parse_side(const std::string& s, const std::string& file) {
    if (s == "L") return Side::Left;
    if (s == "R") return Side::Right;
    if (s == "C") return Side::Center;
    throw InputError(file, "unknown side '" + s + "' (use L, R or C)");
}

json widget_json(const Widget& w) {
    json j = {{"name", w.def.name}, {"parent", w.def.parent}, {"module", w.def.module}, {"type", w.def.type},
              {"side", side_name(w.def.side)}, {"position", vec3_json(w.position)}};
    if (!w.def.mirror.empty()) j["mirror"] = w.def.mirror;
    if (w.def.pivot_only) j["pivot"] = true;
    if (w.locked) j["locked"] = true;
    return j;
}

Widget widget_from_json(const json& j, size_t index, const std::string& file) {
    Widget w;
    w.def.name = json_string(j, "name", {file, "widget " + std::to_string(index)});
    const JsonPlace place{file, "widget '" + w.def.name + "'"};
    w.def.parent = json_string_or(j, "parent", "", place);
    w.def.module = json_string_or(j, "module", "", place);
    // Projects written before module types were stored: the module name's last word.
    w.def.type = json_string_or(j, "type", "", place);
    if (w.def.type.empty()) w.def.type = fallback_module_type(w.def.module);
    w.def.mirror = json_string_or(j, "mirror", "", place);
    w.def.side = parse_side(json_string_or(j, "side", "C", place), file);
    w.def.pivot_only = json_bool_or(j, "pivot", false, place);
    w.position = read_vec3(json_member(j, "position", place), file, "widget '" + w.def.name + "' position");
    w.locked = json_bool_or(j, "locked", false, place);  // projects before locks: none locked
    return w;
}

std::string relative_mesh_path(const std::string& mesh, const std::string& project_path) {
    if (mesh.empty()) return mesh;
    const fs::path base = fs::absolute(project_path).parent_path();
    return fs::absolute(mesh).lexically_normal().lexically_relative(base).generic_string();
}

json library_json(const std::vector<LibraryPose>& library) {
    json out = json::array();
    for (const LibraryPose& p : library) {
        json entry = {{"name", p.name}, {"pose", named_pose_json(p.pose)}};
        if (!p.thumbnail_png.empty()) entry["thumbnail"] = base64_encode(p.thumbnail_png);
        out.push_back(entry);
    }
    return out;
}

std::vector<LibraryPose> library_from_json(const json& j, const std::string& file) {
    if (!j.is_array()) throw InputError(file, "\"poses\" must be an array");
    std::vector<LibraryPose> library;
    for (const json& entry : j) {
        LibraryPose p;
        p.name = json_string(entry, "name", {file, "library pose " + std::to_string(library.size())});
        p.pose = named_pose_from_json(json_member(entry, "pose", {file, "library pose '" + p.name + "'"}), file);
        if (entry.contains("thumbnail")) {
            const auto png = entry["thumbnail"].is_string() ? base64_decode(entry["thumbnail"].get<std::string>()) : std::nullopt;
            if (!png) throw InputError(file, "library pose '" + p.name + "' has a thumbnail that is not base64");
            p.thumbnail_png = *png;
        }
        library.push_back(std::move(p));
    }
    return library;
}

}  // namespace

bool is_project_path(const std::string& path) {
    const std::string ext = ".rig.json";
    return path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

std::string project_to_json(const Project& p, const std::string& project_path) {
    json widgets = json::array();
    for (const Widget& w : p.widgets.widgets) widgets.push_back(widget_json(w));
    json j = {
        {"format", "rigstudio-project"},
        {"version", kFormatVersion},
        {"mesh", relative_mesh_path(p.mesh_path, project_path)},
        {"axes", {{"front", p.axes.front}, {"up", p.axes.up}}},
        {"template", p.template_name},
        {"options", {{"mirror", p.widgets.mirror.enabled},
                     {"centre_on_plane", p.widgets.mirror.centre_on_plane},
                     {"xray", p.options.xray}}},
        {"widgets", widgets},
    };
    if (p.mirror_x != 0.0f) j["axes"]["mirror_x"] = p.mirror_x;
    if (p.turn != 0) j["axes"]["turn"] = 90 * p.turn;
    if (p.yaw != 0.0f) j["axes"]["yaw"] = p.yaw;
    if (!p.pose.controls.empty()) j["pose"] = named_pose_json(p.pose);
    if (!p.library.empty()) j["poses"] = library_json(p.library);
    std::string text = j.dump(2);
    // Clips one to a line, and painted weights on one line: indented, every number would take
    // a line of its own.
    if (!p.clips.empty()) {
        std::string clips = ",\n  \"clips\": [";
        for (size_t i = 0; i < p.clips.size(); ++i) clips += (i ? ",\n    " : "\n    ") + clip_json(p.clips[i]).dump();
        text.insert(text.size() - 2, clips + "\n  ]");
    }
    // Painted weights go on one line: indented, every number would take a line of its own.
    if (p.painted) text.insert(text.size() - 2, ",\n  \"painted_weights\": " + painted_weights_json(*p.painted).dump());
    return text + "\n";
}

Project project_from_json(const std::string& text, const std::string& file) {
    const json j = parse_json(text, file);
    if (!j.is_object() || !j.contains("format") || j["format"] != "rigstudio-project")
        throw InputError(file, "not a RigStudio project (no \"format\": \"rigstudio-project\")");
    const JsonPlace top{file, ""};
    const int version = json_int_or(j, "version", 0, 0, 1 << 30, top);
    if (version > kFormatVersion)
        throw InputError(file, "made by a newer RigStudio (format version " + std::to_string(version) + ")");
    Project p;
    const std::string mesh = json_string_or(j, "mesh", "", top);
    if (!mesh.empty()) p.mesh_path = (fs::absolute(file).parent_path() / mesh).lexically_normal().string();
    if (j.contains("axes")) {
        p.axes.front = json_string_or(j["axes"], "front", "+Z", {file, "\"axes\""});
        p.axes.up = json_string_or(j["axes"], "up", "+Y", {file, "\"axes\""});
        if (j["axes"].contains("mirror_x")) p.mirror_x = float(json_number(j["axes"], "mirror_x", {file, "\"axes\""}));
        const int degrees = json_int_or(j["axes"], "turn", 0, 0, 270, {file, "\"axes\""});
        if (degrees % 90 != 0) throw InputError(file, "\"axes\": \"turn\" is " + std::to_string(degrees) + " (use 0, 90, 180 or 270)");
        p.turn = degrees / 90;
        if (j["axes"].contains("yaw")) {
            p.yaw = float(json_number(j["axes"], "yaw", {file, "\"axes\""}));
            if (!(p.yaw > -45.0f && p.yaw <= 45.0f)) {
                char what[120];
                std::snprintf(what, sizeof what, "\"axes\": \"yaw\" is %g (use more than -45 and at most 45 degrees; \"turn\" takes the quarters)",
                              double(p.yaw));
                throw InputError(file, what);
            }
        }
    }
    p.template_name = json_string_or(j, "template", "", top);
    const json options = j.contains("options") ? j["options"] : json::object();
    const JsonPlace in_options{file, "\"options\""};
    p.widgets.mirror.enabled = json_bool_or(options, "mirror", true, in_options);
    p.widgets.mirror.centre_on_plane = json_bool_or(options, "centre_on_plane", true, in_options);
    p.options.xray = json_bool_or(options, "xray", true, in_options);
    if (!j.contains("widgets") || !j["widgets"].is_array() || j["widgets"].empty())
        throw InputError(file, "the project has no widgets");
    for (const json& w : j["widgets"]) p.widgets.widgets.push_back(widget_from_json(w, p.widgets.widgets.size(), file));
    p.widgets.rebuild_index();
    if (j.contains("pose")) p.pose = named_pose_from_json(j["pose"], file);
    if (j.contains("poses")) p.library = library_from_json(j["poses"], file);
    if (j.contains("painted_weights")) p.painted = painted_weights_from_json(j["painted_weights"], file);
    if (j.contains("clips")) {
        for (const json& c : json_array_member(j, "clips", top)) {
            p.clips.push_back(clip_from_json(c, file, "clip " + std::to_string(p.clips.size())));
            for (size_t k = 0; k + 1 < p.clips.size(); ++k)
                if (p.clips[k].name == p.clips.back().name) throw InputError(file, "two clips are named '" + p.clips[k].name + "'");
        }
    }
    for (const Widget& w : p.widgets.widgets) {
        if (!w.def.parent.empty() && p.widgets.find(w.def.parent) < 0)
            throw InputError(file, "widget '" + w.def.name + "' has parent '" + w.def.parent + "', which does not exist");
        if (!w.def.mirror.empty() && p.widgets.find(w.def.mirror) < 0)
            throw InputError(file, "widget '" + w.def.name + "' has mirror '" + w.def.mirror + "', which does not exist");
    }
    upgrade_project(p, version);
    return p;
}

void save_project(const Project& project, const std::string& path) {
    write_file_atomic(path, project_to_json(project, path));
}

Project load_project(const std::string& path) {
    return project_from_json(read_text_file(path), path);
}

}  // namespace rs
