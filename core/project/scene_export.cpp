#include "core/project/scene_export.h"

#include "core/base/input_error.h"
#include "core/export/bake_clip.h"
#include "core/export/fbx_export.h"
#include "core/export/keep_keys.h"

#include <stdexcept>

namespace rs {

namespace {

// The project as RigStudio reopens the export: its mesh is the file itself, already in
// RigStudio's frame (so default axes, no turn or yaw, the mirror plane at x = 0), with the pose the caller holds.
json export_project(const Scene& scene, const Rig& rig, const RigPose& pose, const std::string& path) {
    Project p = scene.project;
    p.mesh_path = path;
    p.axes = Axes{};
    p.mirror_x = 0.0f;
    p.turn = 0;
    p.yaw = 0.0f;
    p.pose = capture_pose(rig, pose);
    return json::parse(project_to_json(p, path));
}

// The clips the options name ({"all"}: every one), baked over the pose; a name the project does
// not have is an InputError naming it.
std::vector<BakedClip> bake_clips(const Scene& scene, const Rig& rig, const RigPose& pose, const ExportOptions& options,
                                  const std::string& path) {
    std::vector<BakedClip> baked;
    if (options.clips.empty()) return baked;
    const bool all = options.clips.size() == 1 && options.clips[0] == "all";
    std::vector<const Clip*> chosen;
    if (all)
        for (const Clip& c : scene.project.clips) chosen.push_back(&c);
    for (size_t i = 0; !all && i < options.clips.size(); ++i) {
        const Clip* found = nullptr;
        for (const Clip& c : scene.project.clips)
            if (c.name == options.clips[i]) found = &c;
        if (!found) throw InputError(path, "the project has no clip '" + options.clips[i] + "'");
        chosen.push_back(found);
    }
    if (chosen.empty()) return baked;
    ExportSkeleton skeleton;
    try {
        skeleton = export_skeleton(rig.skeleton);
    } catch (const std::invalid_argument& e) {
        throw InputError(path, e.what());
    }
    for (const Clip* c : chosen) {
        baked.push_back(bake_clip(rig, skeleton, *c, pose));
        if (options.keep_keys && !is_fbx_path(path)) keep_keys(rig, skeleton, *c, pose, baked.back());  // FBX takes frames
    }
    return baked;
}

ExportInput gather(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                   const ExportOptions& options, const std::string& path) {
    // The extras need a pose made for this rig; the export's own check reports a mismatch.
    const bool pose_fits = pose.channels.size() == rig.controls.size() && pose.attributes.size() == rig.attributes.size();
    return ExportInput{scene.mesh,
                       rig,
                       pose,
                       weights,
                       scene.project.library,
                       pose_fits && is_export_path(path) && !is_fbx_path(path) ? export_project(scene, rig, pose, path) : json(),
                       scene.project.widgets.size(),
                       pose_fits ? bake_clips(scene, rig, pose, options, path) : std::vector<BakedClip>{}};
}

}  // namespace

ExportReport plan_export(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                         const ExportOptions& options, const std::string& path) {
    const ExportInput input = gather(scene, rig, pose, weights, options, path);
    return is_fbx_path(path) ? plan_fbx_export(input, options, path) : plan_gltf_export(input, options, path);
}

ExportReport export_scene(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                          const ExportOptions& options, const std::string& path) {
    const ExportInput input = gather(scene, rig, pose, weights, options, path);
    return is_fbx_path(path) ? write_fbx_export(input, options, path) : write_gltf_export(input, options, path);
}

}  // namespace rs
