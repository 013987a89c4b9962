#include "core/project/scene_weights.h"

#include "core/base/input_error.h"
#include "core/project/painted_weights.h"
#include "core/skin/rig_binding.h"

namespace rs {

std::vector<std::string> joint_names(const Skeleton& skeleton) {
    std::vector<std::string> names;
    for (const Joint& j : skeleton.joints) names.push_back(j.name);
    return names;
}

SkinWeights scene_weights(const Scene& scene, const Rig& rig, int influences, std::vector<std::string>* notes) {
    WeightOptions options;
    options.max_influences = influences;
    SkinWeights automatic = bind_skin(scene.mesh, rig.skeleton, options);
    if (!scene.project.painted) return automatic;
    return apply_painted_weights(*scene.project.painted, joint_names(rig.skeleton), automatic, notes);
}

void import_weights_file(Scene& scene, const Rig& rig, const SkinWeights& automatic, const std::string& path) {
    const PaintedWeights file = load_weights_file(path);
    if (file.vertex_count != scene.mesh.vertex_count())
        throw InputError(path, "weights for " + std::to_string(file.vertex_count) + " vertices, but the mesh has " +
                                   std::to_string(scene.mesh.vertex_count()));
    const std::vector<std::string> joints = joint_names(rig.skeleton);
    const std::vector<std::string> unknown = unknown_painted_joints(file, joints);
    if (!unknown.empty())
        throw InputError(path, "bone '" + unknown.front() + "' is not a joint of the " + scene.project.template_name + " rig" +
                                   (unknown.size() > 1 ? " (nor are " + std::to_string(unknown.size() - 1) + " more)" : "") +
                                   "; its joints are named like " + joints[std::min<size_t>(1, joints.size() - 1)]);
    const SkinWeights painted = apply_painted_weights(file, joints, automatic, nullptr);
    scene.project.painted = painted_weights_from(joints, painted, &automatic);
}

}  // namespace rs
