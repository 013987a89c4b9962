// rigstudio export: a rigged glTF 2.0 of a mesh or project, built headless (see core/export/gltf_export.h).
#pragma once
#include "core/project/scene.h"
#include "core/project/scene_export.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

// rigstudio export PROJECT.rig.json|MESH [--template ..] [--widgets ..] [--front ..] [--up ..]
//   [--weights WEIGHTS.json] [--pose POSE.json] [--rest] [--poses-as-animations] [--influences 4|8] [--report REPORT.json]
//   --out OUT.glb|OUT.gltf
int command_export(const std::vector<std::string>& argv);

// Binds the skin (options.influences; the project's painted weights over it), exports `scene` built into `rig` in `pose` to `out` and
// prints the report on stdout. Throws InputError naming the file and the problem. Also used by
// `rigstudio build --out`.
ExportReport export_built_scene(const Scene& scene, const Rig& rig, const RigPose& pose, const ExportOptions& options,
                                const std::string& out);

}  // namespace rs
