// rigstudio render --clip (see command_render_clip.h).
#include "app/command_render_clip.h"

#include "app/command_common.h"
#include "core/anim/sample_clip.h"
#include "core/base/input_error.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "render/gl_context.h"
#include "render/offscreen.h"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <filesystem>

namespace rs {
namespace {

int frame_number(const std::string& text, const char* option) {
    size_t used = 0;
    int f = 0;
    try {
        f = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size()) throw UsageError(std::string(option) + " must be whole frame numbers, got '" + text + "'");
    return f;
}

}  // namespace

int render_clip_frames(const Args& args) {
    if (args.has("--frame") == args.has("--frames")) throw UsageError("--clip needs --frame N or --frames A:B");
    int first = 0, last = 0;
    if (args.has("--frame")) {
        first = last = frame_number(args.get("--frame"), "--frame");
    } else {
        const std::string range = args.get("--frames");
        const size_t colon = range.find(':');
        if (colon == std::string::npos) throw UsageError("--frames must be A:B, got '" + range + "'");
        first = frame_number(range.substr(0, colon), "--frames");
        last = frame_number(range.substr(colon + 1), "--frames");
        if (last < first || last - first > 10000) throw UsageError("--frames A:B needs A <= B, at most 10000 frames apart");
    }
    int width = 1280, height = 720;
    if (args.has("--size")) parse_size(args.get("--size"), width, height);
    View view = View::Persp;
    if (args.has("--view") && !parse_view(args.get("--view"), view)) throw UsageError("--view must be front, side, top or persp");
    const std::string& file = args.positional[0];
    const std::string out = args.get("--out");
    int written = 0;
    const int status = run_reporting_errors(file, [&] {
        const Scene scene = open_scene(file, open_options_from(args));
        const Clip* clip = nullptr;
        for (const Clip& c : scene.project.clips)
            if (c.name == args.get("--clip")) clip = &c;
        if (!clip) throw InputError(file, "the project has no clip '" + args.get("--clip") + "'");
        const Rig rig = build_scene_rig(scene).result.rig;
        const RigPose base = resolve_pose(rig, scene.project.pose, file);
        if (args.has("--frames")) std::filesystem::create_directories(out);
        GLFWwindow* window = create_gl_window(width, height, "rigstudio render", false);
        {
            SceneRenderer renderer;
            renderer.set_mesh(scene.mesh);
            renderer.set_skin(bind_skin(scene.mesh, rig.skeleton));
            Camera camera;
            camera.set_view(view);
            camera.frame(scene.bounds);
            DrawOptions draw;
            draw.xray = !args.has("--no-xray");
            RigState state;
            state.resize(rig);
            draw.rig_state = &state;
            draw.rig = args.has("--rig") ? &rig : nullptr;  // the rig's curves following the clip,
            draw.show_widgets = false;                      // else the posed mesh alone
            const BoundClip bound = bind_clip(rig, *clip);
            RigPose pose = base;
            for (int f = first; f <= last; ++f) {
                sample_bound_clip(bound, float(f), pose);
                evaluate(rig, pose, state);
                const std::vector<glm::mat4> skin = rig_skinning_matrices(rig, state);
                draw.skin_matrices = &skin;
                char name[32];
                std::snprintf(name, sizeof name, "frame_%04d.png", f);
                const std::string path = args.has("--frames") ? (std::filesystem::path(out) / name).string() : out;
                save_png(render_offscreen(renderer, scene.project.widgets, scene.bounds, camera, width, height, draw), path);
                ++written;
            }
        }
        glfwDestroyWindow(window);
        glfwTerminate();
    });
    if (status == 0) std::printf("wrote %d frame(s) of clip '%s' to %s\n", written, args.get("--clip").c_str(), out.c_str());
    return status;
}

}  // namespace rs
