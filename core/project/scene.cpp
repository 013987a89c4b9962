#include "core/project/scene.h"

#include "core/base/input_error.h"
#include "core/fit/auto_fit.h"
#include "core/fit/facing.h"
#include "core/fit/place_template.h"
#include "core/fit/upright.h"
#include "core/geom/mirror_plane.h"
#include "core/geom/mirror_yaw.h"
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "core/widgets/widgets_file.h"

#include <algorithm>
#include <cstdio>

namespace rs {

std::string guess_template(const Bounds& bounds) {
    const glm::vec3 size = bounds.size();
    return size.z > 0.9f * size.y ? "quadruped" : "biped";
}

std::string bundled_sample(const std::string& name) {
    const char* env = std::getenv("RIGSTUDIO_ASSETS");
    return std::string(env && *env ? env : RIGSTUDIO_ASSET_DIR) + "/samples/" + name + ".glb";
}

namespace {

// Turns a mesh opened without given axes to face +Z when its shape says it faces elsewhere
// (core/fit/facing.h), and keeps the turn and the mirror plane found on the way in the
// project. The fit's note, or "".
std::string face_front(Scene& scene) {
    const Facing facing = find_facing(scene.mesh);
    scene.project.turn = facing.quarter_turns;
    scene.project.mirror_x = facing.mirror_x;
    if (scene.project.turn == 0) return "";
    turn_about_up(scene.mesh, scene.project.turn);
    return "turned " + std::to_string(90 * scene.project.turn) +
           " degrees about up to face +Z (--front, or the Fit panel's Turn buttons, set it): " + facing.why;
}

// Stands a mesh from a file with no up axis of its own upright when it lies read +Y up
// (core/fit/upright.h): the project keeps the axes that read it so. The fit's note, or "";
// `yaw`: the mirror yaw of the reading chosen, when it was looked at.
std::string stand_upright(Scene& scene, std::optional<float>& yaw) {
    if (!lacks_up_axis(scene.project.mesh_path)) return "";
    const Upright upright = find_upright(scene.mesh);
    yaw = upright.yaw;
    if (!upright.z_up) return "";
    scene.project.axes = z_up_axes();
    stand_up(scene.mesh);
    return "read +Z up, front -Y (--up and --front, or axes in the project, set them): " + upright.why;
}

// Turns a mesh opened without given axes square about up when it was modelled turned off the
// axes (core/geom/mirror_yaw.h; `found`: the yaw find_upright found on the way, if it ran): the
// project keeps the angle. The fit's note, or "".
std::string square_up(Scene& scene, std::optional<float> found) {
    const MirrorYaw yaw = found ? MirrorYaw{*found} : find_mirror_yaw(scene.mesh);
    scene.project.yaw = yaw.degrees;
    if (yaw.degrees == 0.0f) return "";
    yaw_about_up(scene.mesh, yaw.degrees);
    char note[200];
    std::snprintf(note, sizeof note, "turned %.2f degrees about up to put it square: its mirror plane lay across neither X nor Z",
                  double(yaw.degrees));
    return note;
}

void place_widgets(Scene& scene, bool fit) {
    const WidgetTemplate t = load_template(template_path(scene.project.template_name));
    scene.project.widgets = place_and_fit(t, scene.mesh, scene.bounds, fit, scene.fit);
}

// The widgets placed and fitted again on `next`'s mesh, with a note on top of the fit's saying
// why and how many widgets of parts added by hand to `before` were dropped: not the old
// template's nor the parts the fit had added (its report), which the fit makes again.
void refit(Scene& next, const Scene& before, std::string note) {
    place_widgets(next, true);
    const WidgetSet old_template = place_template(load_template(template_path(before.project.template_name)), before.bounds);
    const std::vector<std::string>& fit_parts = before.fit.parts_added;
    int dropped = 0;
    for (const Widget& w : before.project.widgets.widgets) {
        const bool by_hand = old_template.find(w.def.name) < 0 && std::find(fit_parts.begin(), fit_parts.end(), w.def.name) == fit_parts.end();
        dropped += by_hand && next.project.widgets.find(w.def.name) < 0;
    }
    if (dropped) note += " (" + std::to_string(dropped) + " widgets of parts added by hand dropped: Add part brings them back)";
    next.fit.notes.insert(next.fit.notes.begin(), note);
}

}  // namespace

Scene turn_scene(const Scene& scene, int quarter_turns) {
    Scene next = scene;
    Project& p = next.project;
    const int q = quarters_0_to_3(quarter_turns);
    p.turn = quarters_0_to_3(p.turn + q);
    shift_x(next.mesh, p.mirror_x);  // back where the turn left it, then turned further
    turn_about_up(next.mesh, q);
    p.mirror_x = find_mirror_plane(next.mesh);
    shift_x(next.mesh, -p.mirror_x);
    next.bounds = compute_bounds(next.mesh);
    refit(next, scene, "turned " + std::to_string(90 * q) + " degrees about up by hand: the template placed and fitted again");
    return next;
}

Scene reread_scene(const Scene& scene, const Axes& axes) {
    Scene next = scene;
    Project& p = next.project;
    glm::mat3 to_new;
    try {
        to_new = axes_to_canonical(axes) * glm::transpose(axes_to_canonical(p.axes));
    } catch (const std::invalid_argument& e) {
        throw InputError(p.mesh_path, e.what());
    }
    shift_x(next.mesh, p.mirror_x);  // back to the file's frame: off x = 0, unturned, the old axes undone
    turn_about_up(next.mesh, -p.turn);
    yaw_about_up(next.mesh, -p.yaw);
    for (glm::vec3& v : next.mesh.positions) v = to_new * v;
    for (glm::vec3& n : next.mesh.normals) n = to_new * n;
    p.axes = axes;
    const std::string square = square_up(next, std::nullopt);
    const std::string facing = face_front(next);
    shift_x(next.mesh, -p.mirror_x);
    next.bounds = compute_bounds(next.mesh);
    p.template_name = choose_template(next.mesh, guess_template(next.bounds));
    const bool same_template = p.template_name == scene.project.template_name;
    const std::string read = "read " + axes.up + " up, front " + axes.front + " by hand: the ";
    refit(next, scene, read + (same_template ? "template" : p.template_name + " template (was " + scene.project.template_name + ")") + " placed and fitted again");
    if (!facing.empty()) next.fit.notes.insert(next.fit.notes.begin() + 1, facing);
    if (!square.empty()) next.fit.notes.insert(next.fit.notes.begin() + 1, square);
    return next;
}

Scene open_scene(const std::string& path, const OpenOptions& options) {
    Scene scene;
    if (is_project_path(path)) {
        scene.project = load_project(path);
        scene.project_path = path;
        const bool turned = options.axes && (options.axes->front != scene.project.axes.front || options.axes->up != scene.project.axes.up);
        if (options.axes) scene.project.axes = *options.axes;
        if (scene.project.mesh_path.empty()) throw InputError(path, "the project names no mesh");
        scene.mesh = load_mesh(scene.project.mesh_path, scene.project.axes);
        if (turned) {  // the turns and the plane were for other axes
            scene.project.turn = 0, scene.project.yaw = 0.0f;
            scene.project.mirror_x = find_mirror_plane(scene.mesh);
        } else {
            yaw_about_up(scene.mesh, scene.project.yaw);
            turn_about_up(scene.mesh, scene.project.turn);
        }
        shift_x(scene.mesh, -scene.project.mirror_x);
        scene.bounds = compute_bounds(scene.mesh);
    } else if (const std::string extras = read_gltf_project_extras(path); !extras.empty()) {
        // A RigStudio export: the project rides in the file, whose mesh is the mesh it was made
        // from, already in RigStudio's frame; the widgets come back instead of the template.
        scene.project = project_from_json(extras, path);
        scene.project.mesh_path = path;
        scene.project.axes = options.axes.value_or(Axes{});
        scene.mesh = load_mesh(path, scene.project.axes);
        scene.bounds = compute_bounds(scene.mesh);
    } else {
        scene.project.mesh_path = path;
        scene.project.axes = options.axes.value_or(Axes{});
        scene.mesh = load_mesh(path, scene.project.axes);
        const bool find_front = !options.axes && options.fit;
        std::optional<float> yaw;
        const std::string up = find_front ? stand_upright(scene, yaw) : "";
        const std::string square = find_front ? square_up(scene, yaw) : "";
        const std::string facing = find_front ? face_front(scene) : "";
        if (!find_front) scene.project.mirror_x = find_mirror_plane(scene.mesh);
        shift_x(scene.mesh, -scene.project.mirror_x);
        scene.bounds = compute_bounds(scene.mesh);
        const std::string guess = guess_template(scene.bounds);
        scene.project.template_name = options.template_name.value_or(options.fit ? choose_template(scene.mesh, guess) : guess);
        place_widgets(scene, options.fit);
        if (scene.project.mirror_x != 0.0f) {
            char note[120];
            std::snprintf(note, sizeof note, "the character's mirror plane was at x = %g (after the axes' turn): moved to x = 0",
                          double(scene.project.mirror_x));
            scene.fit.notes.insert(scene.fit.notes.begin(), note);
        }
        if (!facing.empty()) scene.fit.notes.insert(scene.fit.notes.begin(), facing);
        if (!square.empty()) scene.fit.notes.insert(scene.fit.notes.begin(), square);
        if (!up.empty()) scene.fit.notes.insert(scene.fit.notes.begin(), up);
    }
    if (!options.widgets_file.empty()) apply_widgets_file(scene.project.widgets, options.widgets_file);
    return scene;
}

}  // namespace rs
