#include "core/project/scene_export.h"

#include "core/export/fbx_export.h"

namespace rs {

namespace {

// The project as RigStudio reopens the export: its mesh is the file itself, already in
// RigStudio's frame (so default axes), with the pose the caller holds.
json export_project(const Scene& scene, const Rig& rig, const RigPose& pose, const std::string& path) {
    Project p = scene.project;
    p.mesh_path = path;
    p.axes = Axes{};
    p.pose = capture_pose(rig, pose);
    return json::parse(project_to_json(p, path));
}

ExportInput gather(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                   const std::string& path) {
    // The extras need a pose made for this rig; the export's own check reports a mismatch.
    const bool pose_fits = pose.channels.size() == rig.controls.size() && pose.attributes.size() == rig.attributes.size();
    return ExportInput{scene.mesh, rig, pose, weights, scene.project.library,
                       pose_fits && is_export_path(path) && !is_fbx_path(path) ? export_project(scene, rig, pose, path) : json(),
                       scene.project.widgets.size()};
}

}  // namespace

ExportReport plan_export(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                         const ExportOptions& options, const std::string& path) {
    const ExportInput input = gather(scene, rig, pose, weights, path);
    return is_fbx_path(path) ? plan_fbx_export(input, options, path) : plan_gltf_export(input, options, path);
}

ExportReport export_scene(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                          const ExportOptions& options, const std::string& path) {
    const ExportInput input = gather(scene, rig, pose, weights, path);
    return is_fbx_path(path) ? write_fbx_export(input, options, path) : write_gltf_export(input, options, path);
}

}  // namespace rs
