#include "app/command_build.h"

#include "app/command_common.h"
#include "app/command_export.h"
#include "core/base/atomic_write.h"
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene_rig.h"
#include "core/project/scene_weights.h"
#include "core/skin/rig_binding.h"
#include "core/fit/fit_report_json.h"
#include "core/rig/build_report.h"

#include <chrono>
#include <cstdio>
#include <map>

namespace rs {

// rigstudio build MESH|PROJECT [--template ..] [--widgets ..] [--no-fit] [--weights W.json] [--save P.rig.json]
//   [--report R.json] [--out OUT.glb|OUT.fbx]
int command_build(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, with_open_options({"--save", "--report", "--out", "--weights"}), {"--no-fit"});
    if (args.positional.size() != 1) throw UsageError("build needs one FILE");
    if (args.has("--out") && !is_export_path(args.get("--out"))) throw UsageError("--out must end with .glb, .gltf or .fbx");
    return run_reporting_errors(args.positional[0], [&] {
        const auto t0 = std::chrono::steady_clock::now();
        Scene scene = open_scene(args.positional[0], open_options_from(args));
        const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const RigBuildOutput out = build_scene_rig(scene);
        std::map<std::string, double> timings = out.timings_ms;
        timings["load"] = load_ms;
        for (const GuideIssue& g : out.checks) std::fprintf(stderr, "rigstudio: %s\n", format_guide_issue(g).c_str());
        // Weights from a file become the project's painted weights (saved, and exported by --out).
        if (args.has("--weights"))
            import_weights_file(scene, out.result.rig, bind_skin(scene.mesh, out.result.rig.skeleton), args.get("--weights"));
        if (args.has("--save")) save_project(scene.project, args.get("--save"));
        print_fit_notes(scene.fit);
        if (args.has("--report")) {
            json report = build_report_json(scene.project.template_name, out.result, out.checks, timings);
            report["fit"] = fit_report_json(scene.fit);
            write_file_atomic(args.get("--report"), report.dump(2) + "\n");
        }
        std::printf("built %s rig: %zu joints, %zu controls, %zu modules in %.1f ms\n", scene.project.template_name.c_str(),
                    out.result.rig.skeleton.joints.size(), out.result.rig.controls.size(), out.result.rig.modules.size(),
                    out.timings_ms.at("build"));
        if (args.has("--out"))  // export straight after the build, in the project's pose
            export_built_scene(scene, out.result.rig, resolve_pose(out.result.rig, scene.project.pose, args.positional[0]), {},
                               args.get("--out"));
    });
}

}  // namespace rs
