#include "app/commands.h"
#include "app/command_export.h"
#include "app/command_make_samples.h"

#include "core/io/atomic_write.h"
#include "core/io/input_error.h"
#include "core/io/json_util.h"
#include "core/io/mesh_load.h"
#include "core/io/weights_files.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skin_weights.h"
#include "core/rig/build_report.h"
#include "core/rig/pose_file.h"
#include "core/rig/scene_rig.h"
#include "core/io/widgets_file.h"
#include "core/project/scene.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "ui/app_window.h"

#include <GLFW/glfw3.h>

#include <chrono>
#include <optional>
#include <cstdio>

namespace rs {

const std::set<std::string> kOpenOptions = {"--template", "--widgets", "--front", "--up"};

namespace {

std::set<std::string> with_open_options(std::set<std::string> extra) {
    extra.insert(kOpenOptions.begin(), kOpenOptions.end());
    return extra;
}

int report_error(const std::exception& e) {
    std::fprintf(stderr, "rigstudio: %s\n", e.what());
    return 1;
}

}  // namespace

int run_reporting_errors(const std::string& input, const std::function<void()>& work) {
    try {
        work();
    } catch (const BuildError& e) {
        std::fprintf(stderr, "rigstudio: %s: %s\n", input.c_str(), e.what());
        return 1;
    } catch (const std::exception& e) {
        return report_error(e);
    }
    return 0;
}

OpenOptions open_options_from(const Args& args) {
    OpenOptions o;
    if (args.has("--template")) o.template_name = args.get("--template");
    if (args.has("--front") || args.has("--up")) o.axes = Axes{args.get("--front", "+Z"), args.get("--up", "+Y")};
    o.widgets_file = args.get("--widgets");
    return o;
}

std::string input_file(const Args& args) {
    if (args.positional.size() > 1) throw UsageError("expected one FILE, got " + std::to_string(args.positional.size()));
    return args.positional.empty() ? bundled_sample("quadruped") : args.positional[0];
}

int command_render(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--out", "--size", "--view", "--heat", "--pose"}), {"--no-xray", "--rig"});
    if (args.positional.size() != 1) throw UsageError("render needs one FILE");
    if (!args.has("--out")) throw UsageError("render needs --out IMAGE.png");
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
            if (args.has("--rig") || args.has("--heat") || args.has("--pose")) {  // the built rig instead of the widgets
                rig = build_scene_rig(scene).result.rig;
                state.resize(*rig);
                evaluate(*rig, args.has("--pose") ? load_pose(*rig, args.get("--pose")) : rest_pose(*rig), state);
                draw.rig = &*rig;
                draw.rig_state = &state;
            }
            if (args.has("--pose")) {  // the mesh skinned on the GPU into the pose
                const SkinWeights w = bind_skin(scene.mesh, rig->skeleton);
                renderer.set_skin(w);
                const std::vector<glm::mat4> inverse_bind = inverse_bind_matrices(rig->skeleton);
                for (size_t j = 0; j < inverse_bind.size(); ++j) skin.push_back(joint_world(*rig, state, int(j)) * inverse_bind[j]);
                draw.skin_matrices = &skin;
            }
            if (args.has("--heat")) {  // one joint's skin weights as a heat map on the opaque mesh
                const int joint = rig->skeleton.find(args.get("--heat"));
                if (joint < 0) throw InputError(args.positional[0], "the rig has no joint '" + args.get("--heat") + "'");
                const SkinWeights w = bind_skin(scene.mesh, rig->skeleton);
                std::vector<float> heat(w.vertex_count(), 0.0f);
                for (size_t v = 0; v < heat.size(); ++v)
                    for (int i = 0; i < w.slots; ++i)
                        if (w.bones[v * w.slots + i] == joint) heat[v] += w.weights[v * w.slots + i];
                renderer.set_heat(heat);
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

int command_widgets(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--out"}), {});
    if (args.positional.size() != 1) throw UsageError("widgets needs one FILE");
    if (!args.has("--out")) throw UsageError("widgets needs --out WIDGETS.json");
    try {
        const Scene scene = open_scene(args.positional[0], open_options_from(args));
        save_widgets_file(scene.project.widgets, scene.project.template_name, args.get("--out"));
        std::printf("wrote %zu widgets (%s) to %s\n", scene.project.widgets.size(), scene.project.template_name.c_str(),
                    args.get("--out").c_str());
    } catch (const std::exception& e) {
        return report_error(e);
    }
    return 0;
}

int command_gui(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--size"}), {});
    GuiOptions gui;
    gui.file = input_file(args);
    gui.open = open_options_from(args);
    if (args.has("--size")) parse_size(args.get("--size"), gui.width, gui.height);
    return run_gui(gui);
}

}  // namespace rs

namespace rs {

int command_make_samples_cli(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, {"--out"}, {});
    if (!args.positional.empty()) throw UsageError("make-samples takes no FILE");
    if (!args.has("--out")) throw UsageError("make-samples needs --out DIR");
    return run_make_samples(args.get("--out"));
}

}  // namespace rs

namespace rs {

// rigstudio build MESH|PROJECT [--template ..] [--widgets ..] [--save P.rig.json] [--report R.json] [--out OUT.glb]
int command_build(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--save", "--report", "--out"}), {});
    if (args.positional.size() != 1) throw UsageError("build needs one FILE");
    if (args.has("--out") && !is_export_path(args.get("--out"))) throw UsageError("--out must end with .glb or .gltf");
    return run_reporting_errors(args.positional[0], [&] {
        const auto t0 = std::chrono::steady_clock::now();
        Scene scene = open_scene(args.positional[0], open_options_from(args));
        const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const RigBuildOutput out = build_scene_rig(scene);
        std::map<std::string, double> timings = out.timings_ms;
        timings["load"] = load_ms;
        for (const GuideIssue& g : out.checks) std::fprintf(stderr, "rigstudio: %s\n", format_guide_issue(g).c_str());
        if (args.has("--save")) save_project(scene.project, args.get("--save"));
        if (args.has("--report"))
            write_file_atomic(args.get("--report"), build_report_json(scene.project.template_name, out.result, out.checks, timings).dump(2) + "\n");
        std::printf("built %s rig: %zu joints, %zu controls, %zu modules in %.1f ms\n", scene.project.template_name.c_str(),
                    out.result.rig.skeleton.joints.size(), out.result.rig.controls.size(), out.result.rig.modules.size(),
                    out.timings_ms.at("build"));
        if (args.has("--out"))  // export straight after the build, in the project's pose
            export_built_scene(scene, out.result.rig, resolve_pose(out.result.rig, scene.project.pose, args.positional[0]), {},
                               args.get("--out"));
    });
}

}  // namespace rs

namespace rs {

// rigstudio weights MESH --skeleton SKEL.json --out WEIGHTS.json [--influences 4|8] [--report R.json]
int command_weights(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, {"--skeleton", "--out", "--influences", "--report", "--front", "--up"}, {});
    if (args.positional.size() != 1) throw UsageError("weights needs one MESH");
    if (!args.has("--skeleton") || !args.has("--out")) throw UsageError("weights needs --skeleton SKELETON.json and --out WEIGHTS.json");
    const std::string influences = args.get("--influences", "4");
    if (influences != "4" && influences != "8") throw UsageError("--influences must be 4 or 8");
    try {
        const auto t0 = std::chrono::steady_clock::now();
        Axes axes{args.get("--front", "+Z"), args.get("--up", "+Y")};
        const Mesh mesh = load_mesh(args.positional[0], axes);
        const std::vector<Bone> bones = load_skeleton_bones(args.get("--skeleton"));
        const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        WeightOptions options;
        options.max_influences = std::stoi(influences);
        int last = -1;
        options.progress = [&last](float f) {  // from worker threads: print each 10% once
            const int tenth = int(f * 10.0f);
            if (tenth != last) {
                last = tenth;
                std::fprintf(stderr, "\rrigstudio: weights %3d%%", tenth * 10);
            }
        };
        WeightReport report;
        const SkinWeights weights = compute_skin_weights(mesh, bones, options, &report);
        std::fprintf(stderr, "\rrigstudio: weights 100%%\n");
        save_weights_file(args.get("--out"), bones, weights, mesh.positions);
        report.timings_ms["load"] = load_ms;
        if (args.has("--report")) {
            json pieces = json::array();
            for (const PieceReport& p : report.pieces)
                pieces.push_back({{"vertices", p.vertices}, {"method", p.method}, {"reason", p.reason}});
            json timings = json::object();
            for (const auto& [stage, ms] : report.timings_ms) timings[stage] = ms;
            write_file_atomic(args.get("--report"), json({{"pieces", pieces}, {"timings_ms", timings},
                                                          {"vertices", mesh.vertex_count()}, {"bones", bones.size()}}).dump(2) + "\n");
        }
        std::printf("wrote weights of %zu vertices for %zu bones to %s\n", mesh.vertex_count(), bones.size(), args.get("--out").c_str());
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "rigstudio: %s: %s\n", args.get("--skeleton").c_str(), e.what());
        return 1;
    } catch (const std::exception& e) {
        return report_error(e);
    }
    return 0;
}

}  // namespace rs
