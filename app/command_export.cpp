#include "app/command_export.h"

#include "app/command_common.h"
#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/pose/named_pose.h"
#include "core/pose/pose_file.h"
#include "core/project/scene_rig.h"
#include "core/project/scene_weights.h"
#include "core/skin/rig_binding.h"

#include <algorithm>
#include <cstdio>

namespace rs {

ExportReport export_built_scene(const Scene& scene, const Rig& rig, const RigPose& pose, const ExportOptions& options,
                                const std::string& out) {
    std::vector<std::string> notes;  // painted weights that could not be kept
    const SkinWeights weights = scene_weights(scene, rig, options.influences, &notes);
    for (const std::string& n : notes) std::fprintf(stderr, "rigstudio: %s\n", n.c_str());
    const ExportReport report = export_scene(scene, rig, pose, weights, options, out);
    std::printf("export report for %s:\n", out.c_str());
    for (const std::string& line : export_report_lines(report)) std::printf("  %s\n", line.c_str());
    std::printf("wrote %s (%zu bytes)\n", out.c_str(), report.bytes);
    return report;
}

int command_export(const std::vector<std::string>& argv) {
    std::set<std::string> valued = {"--pose", "--influences", "--out", "--report", "--weights", "--clips"};
    valued.insert(kOpenOptions.begin(), kOpenOptions.end());
    const Args args = parse_args(argv, valued, {"--rest", "--poses-as-animations", "--bake-all"});
    if (args.positional.size() != 1) throw UsageError("export needs one FILE (a project or a mesh)");
    if (!args.has("--out")) throw UsageError("export needs --out OUT.glb, OUT.gltf or OUT.fbx");
    if (!is_export_path(args.get("--out"))) throw UsageError("--out must end with .glb, .gltf or .fbx");
    const std::string influences = args.get("--influences", "4");
    if (influences != "4" && influences != "8") throw UsageError("--influences must be 4 or 8");
    ExportOptions options;
    options.rest = args.has("--rest");
    options.poses_as_animations = args.has("--poses-as-animations");
    options.keep_keys = !args.has("--bake-all");  // every joint every frame, as before keys were kept
    options.influences = std::stoi(influences);
    if (args.has("--clips")) {  // all, or NAME,NAME,...
        const std::string list = args.get("--clips");
        for (size_t start = 0; start <= list.size();) {
            const size_t comma = std::min(list.find(',', start), list.size());
            if (comma == start) throw UsageError("--clips needs 'all' or clip names separated by commas, got '" + list + "'");
            options.clips.push_back(list.substr(start, comma - start));
            start = comma + 1;
        }
    }
    const std::string& input = args.positional[0];
    return run_reporting_errors(input, [&] {
        Scene scene = open_scene(input, open_options_from(args));
        const Rig rig = build_scene_rig(scene).result.rig;
        if (args.has("--weights")) import_weights_file(scene, rig, bind_skin(scene.mesh, rig.skeleton), args.get("--weights"));
        const RigPose pose = args.has("--pose") ? load_pose(rig, args.get("--pose"))
                                                : resolve_pose(rig, scene.project.pose, input);
        const ExportReport report = export_built_scene(scene, rig, pose, options, args.get("--out"));
        if (args.has("--report")) write_file_atomic(args.get("--report"), export_report_json(report).dump(2) + "\n");
    });
}

}  // namespace rs
