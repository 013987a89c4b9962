// rigstudio pose (see command_pose.h). The pose file is blended in from the project's current
// pose (--blend PERCENT, default 100), mirrored first with --mirror, and stored by name as
// the project's current pose; --add-to-library NAME also keeps it in the pose library, with a
// thumbnail when a display is available. Bad input writes nothing.
#include "app/command_pose.h"

#include "app/command_common.h"
#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/pose/pose_ops.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"
#include "render/gl_context.h"
#include "render/pose_thumbnail.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>

namespace rs {
namespace {

// --blend PERCENT: a number from 0 to 100.
float blend_weight(const Args& args) {
    if (!args.has("--blend")) return 1.0f;
    const std::string text = args.get("--blend");
    size_t used = 0;
    float percent = NAN;
    try {
        percent = std::stof(text, &used);
    } catch (const std::exception&) {
    }
    if (used != text.size() || !(percent >= 0.0f && percent <= 100.0f))
        throw UsageError("--blend must be a percentage from 0 to 100, got '" + text + "'");
    return percent / 100.0f;
}

NamedPose read_pose_file(const std::string& path) { return named_pose_from_json(parse_json(read_text_file(path), path), path); }

size_t attribute_count(const NamedPose& pose) {
    size_t n = 0;
    for (const auto& [name, c] : pose.controls) n += c.attributes.size();
    return n;
}

// A thumbnail rendered off-screen, or "" with a note on stderr when there is no display.
std::string thumbnail(const Scene& scene, const Rig& rig, const NamedPose& pose, const std::string& name) {
    std::string png;
    try {
        GLFWwindow* window = create_gl_window(64, 64, "rigstudio pose", false);
        png = render_pose_thumbnail(scene, rig, resolve_pose(rig, pose, name), bind_skin(scene.mesh, rig.skeleton));
        glfwDestroyWindow(window);
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "rigstudio: note: pose '%s' saved without a thumbnail (%s)\n", name.c_str(), e.what());
    }
    glfwTerminate();
    return png;
}

// Adds the pose to the library, replacing an entry of the same name.
void add_to_library(Project& project, LibraryPose entry) {
    for (LibraryPose& p : project.library)
        if (p.name == entry.name) {
            p = std::move(entry);
            return;
        }
    project.library.push_back(std::move(entry));
}

}  // namespace

int command_pose(const std::vector<std::string>& argv) {
    std::set<std::string> valued = {"--pose", "--out", "--blend", "--add-to-library"};
    valued.insert(kOpenOptions.begin(), kOpenOptions.end());
    const Args args = parse_args(argv, valued, {"--mirror"});
    if (args.positional.size() != 1) throw UsageError("pose needs one FILE (a project or a mesh)");
    if (!args.has("--pose") || !args.has("--out")) throw UsageError("pose needs --pose POSE.json and --out POSED.rig.json");
    if (args.has("--add-to-library") && args.get("--add-to-library").empty()) throw UsageError("--add-to-library needs a NAME");
    ApplyPoseOptions apply;
    apply.weight = blend_weight(args);
    apply.mirror = args.has("--mirror");
    const std::string& file = args.positional[0];
    return run_reporting_errors(file, [&] {
        Scene scene = open_scene(file, open_options_from(args));
        const Rig rig = build_scene_rig(scene).result.rig;
        const RigPose current = resolve_pose(rig, scene.project.pose, file);
        const NamedPose named = read_pose_file(args.get("--pose"));
        scene.project.pose = capture_pose(rig, apply_named_pose(rig, current, named, apply, args.get("--pose")));
        if (args.has("--add-to-library")) {
            const std::string name = args.get("--add-to-library");
            add_to_library(scene.project, {name, scene.project.pose, thumbnail(scene, rig, scene.project.pose, name)});
        }
        save_project(scene.project, args.get("--out"));
        std::printf("posed %zu controls (%zu attributes) of %s%s at %g%%: wrote %s", scene.project.pose.controls.size(),
                    attribute_count(scene.project.pose), file.c_str(), apply.mirror ? " mirrored" : "", apply.weight * 100.0f,
                    args.get("--out").c_str());
        if (args.has("--add-to-library")) std::printf(" (pose library: %zu poses)", scene.project.library.size());
        std::printf("\n");
    });
}

}  // namespace rs
