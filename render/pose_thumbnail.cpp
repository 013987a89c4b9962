// Pose thumbnails (see pose_thumbnail.h). The mesh is skinned on the CPU (linear blend, as the
// viewport's shader does): the posed positions give the bounds to frame, so a raised arm stays
// in the picture.
#include "render/pose_thumbnail.h"

#include "core/rig/evaluate.h"
#include "core/skin/rig_skinning.h"
#include "core/skin/skinning.h"
#include "render/offscreen.h"

#include <stdexcept>

namespace rs {
namespace {

Bounds bounds_of(const std::vector<glm::vec3>& points) {
    Bounds b{points.empty() ? glm::vec3(0.0f) : points[0], points.empty() ? glm::vec3(0.0f) : points[0]};
    for (const glm::vec3& p : points) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

}  // namespace

std::string render_pose_thumbnail(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights, int size) {
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    const std::vector<glm::mat4> matrices = rig_skinning_matrices(rig, state);

    const Mesh& mesh = scene.mesh;
    if (weights.vertex_count() != mesh.vertex_count())
        throw std::invalid_argument("skin weights for " + std::to_string(weights.vertex_count()) + " vertices, the mesh has " +
                                    std::to_string(mesh.vertex_count()));
    std::vector<glm::vec3> positions(mesh.positions.size()), normals(mesh.normals.size());
    skin_linear(weights, matrices, mesh.positions, mesh.normals, positions, normals);

    SceneRenderer renderer;
    renderer.set_mesh(mesh);
    renderer.set_vertices(positions, normals);
    const Bounds posed = bounds_of(positions);
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(posed);
    DrawOptions draw;
    draw.xray = false;
    draw.show_grid = false;
    draw.show_widgets = false;
    return encode_png(render_offscreen(renderer, scene.project.widgets, posed, camera, size, size, draw));
}

}  // namespace rs
