#include "app/command_render.h"

#include "app/command_common.h"
#include "app/command_render_clip.h"
#include "app/render_explain.h"
#include "core/base/input_error.h"
#include "core/pose/named_pose.h"
#include "core/pose/pose_file.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/joint_heat.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "render/gl_context.h"
#include "render/offscreen.h"

#include <GLFW/glfw3.h>
#include <cstdio>
#include <optional>

namespace rs {

int command_render(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv,
                                 with_open_options({"--out", "--size", "--view", "--heat", "--pose", "--clip", "--frame", "--frames",
                                                    "--explain", "--teach-off"}),
                                 {"--no-xray", "--rig", "--no-fit"});
    if (args.positional.size() != 1) throw UsageError("render needs one FILE");
    if (!args.has("--out")) throw UsageError("render needs --out IMAGE.png");
    if (args.has("--clip")) return render_clip_frames(args);  // animation frames (command_render_clip.h)
    int width = 1280, height = 720;
    if (args.has("--size")) parse_size(args.get("--size"), width, height);
    View view = View::Persp;
    if (args.has("--view") && !parse_view(args.get("--view"), view))
        throw UsageError("--view must be front, side, top or persp");
    try {
        const Scene scene = open_scene(args.positional[0], open_options_from(args));
        GLFWwindow* window = create_gl_window(width, height, "rigstudio render", false);
        {
            SceneRenderer renderer;
            renderer.set_mesh(scene.mesh);
            Camera camera;
            camera.set_view(view);
            camera.frame(scene.bounds);
            DrawOptions draw;
            draw.xray = !args.has("--no-xray");
            std::optional<Rig> rig;
            RigState state;
            std::vector<glm::mat4> skin;
            std::vector<OverlayLine> overlay;
            const bool explain = args.has("--explain");
            if (args.has("--rig") || args.has("--heat") || args.has("--pose") || explain) {  // the built rig instead of the widgets
                rig = build_scene_rig(scene).result.rig;
                state.resize(*rig);
                RigPose pose = args.has("--pose") ? load_pose(*rig, args.get("--pose")) : rest_pose(*rig);
                if (explain && !args.has("--pose")) pose = resolve_pose(*rig, scene.project.pose, args.positional[0]);
                evaluate(*rig, pose, state);
                if (explain) {  // the teaching overlay (issue #14), with any mechanisms switched off
                    const TeachSwitches off = parse_teach_off(args.has("--teach-off") ? args.get("--teach-off") : "");
                    explain_for_render(*rig, pose, state, args.get("--explain"), off, camera, height, args.positional[0],
                                       overlay);
                    draw.overlay = &overlay;
                }
                draw.rig = &*rig;
                draw.rig_state = &state;
            }
            if (args.has("--pose")) {  // the mesh skinned on the GPU into the pose
                const SkinWeights w = bind_skin(scene.mesh, rig->skeleton);
                renderer.set_skin(w);
                skin = rig_skinning_matrices(*rig, state);
                draw.skin_matrices = &skin;
            }
            if (args.has("--heat")) {  // one joint's skin weights as a heat map on the opaque mesh
                const int joint = rig->skeleton.find(args.get("--heat"));
                if (joint < 0) throw InputError(args.positional[0], "the rig has no joint '" + args.get("--heat") + "'");
                const SkinWeights w = bind_skin(scene.mesh, rig->skeleton);
                renderer.set_heat(joint_heat(w, joint));
                draw.xray = false;
            }
            save_png(render_offscreen(renderer, scene.project.widgets, scene.bounds, camera, width, height, draw),
                     args.get("--out"));
        }
        glfwDestroyWindow(window);
        glfwTerminate();
    } catch (const std::exception& e) {
        return report_error(e);
    }
    std::printf("wrote %s\n", args.get("--out").c_str());
    return 0;
}

}  // namespace rs
