#include "fuzz/fuzz_targets.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/io/assimp_skin.h"
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "core/pose/pose_file.h"
#include "core/project/project.h"
#include "core/skin/weights_files.h"
#include "core/widgets/widget_template.h"
#include "core/widgets/widgets_file.h"

namespace rs::fuzz {

namespace {

bool is_gltf(const std::string& path) {
    return path.size() > 5 && (path.compare(path.size() - 4, 4, ".glb") == 0 || path.compare(path.size() - 5, 5, ".gltf") == 0);
}

// A glTF is also read for its skin and for the project in its extras, as `weights` and
// opening an export do. A file without a skin is refused there, which is a refusal like any.
size_t read_gltf_extras_and_skin(const std::string& path) {
    const std::string project = read_gltf_project_extras(path);
    if (!project.empty()) {
        try {
            project_from_json(project, path);
        } catch (const InputError&) {  // the mesh was fine; the extras are checked as a project
        }
    }
    return read_gltf_skin(path).names.size();
}

}  // namespace

ReadSummary read_input(const std::string& path, Target target, const FuzzContext& context) {
    switch (target) {
        case Target::Mesh: {
            const Mesh mesh = load_mesh(path);
            if (is_gltf(path)) read_gltf_extras_and_skin(path);
            if (path.ends_with(".fbx") || path.ends_with(".dae")) {
                try {
                    read_assimp_skin(path);  // a file without bones is refused there, like any refusal
                } catch (const InputError&) {
                }
            }
            return {mesh.vertex_count()};
        }
        case Target::Project: return {load_project(path).widgets.widgets.size()};
        case Target::Widgets: {
            WidgetSet set = context.widgets;
            apply_widgets_file(set, path);
            return {set.widgets.size()};
        }
        case Target::Pose: return {load_pose(context.rig, path).channels.size()};
        case Target::Skeleton: return {load_skeleton_bones(path).size()};
        case Target::Weights: return {load_weights_by_name(path).size()};
        case Target::Template: return {parse_template(read_text_file(path), path).widgets.size()};
    }
    return {};
}

}  // namespace rs::fuzz
