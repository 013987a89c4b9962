// Exporting a scene's rig as glTF or FBX (by the path's extension): the scene's mesh, its pose
// library and the project (to reopen a glTF export in RigStudio) gathered for
// core/export/gltf_export.h or core/export/fbx_export.h.
#pragma once
#include "core/export/gltf_export.h"
#include "core/project/scene.h"

#include <string>

namespace rs {

// What an export of `scene` built into `rig`, posed by `pose`, skinned by `weights` would
// carry, without writing anything. Throws InputError(path, problem) when it cannot be exported.
ExportReport plan_export(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                         const ExportOptions& options, const std::string& path);

// Writes the export to `path` (.glb, .gltf or .fbx); see write_gltf_export and write_fbx_export.
ExportReport export_scene(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                          const ExportOptions& options, const std::string& path);

}  // namespace rs
