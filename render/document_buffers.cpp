#include "render/document_buffers.h"

namespace rs {

std::vector<std::string> DocumentBuffers::sync(const Document& doc, SceneRenderer& renderer) {
    const Revisions& now = doc.revisions();
    std::vector<std::string> problems;
    if (now.mesh != uploaded_.mesh) problems = renderer.set_mesh(doc.scene().mesh);
    if (now.weights != uploaded_.weights && doc.weights()) renderer.set_skin(*doc.weights());
    const size_t vertices = doc.scene().mesh.vertex_count();
    if (now.skinned != uploaded_.skinned && doc.skinned_positions().size() == vertices)
        renderer.set_vertices(doc.skinned_positions(), doc.skinned_normals());
    if (now.heat != uploaded_.heat) renderer.set_heat(doc.heat());
    uploaded_ = now;
    return problems;
}

}  // namespace rs

