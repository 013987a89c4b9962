#include "core/export/gltf_save.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/export/gltf_mesh.h"

#include <cmath>
#include <sstream>

namespace rs {
namespace {

// Rejects what would make an invalid file, with the reason for the message.
void validate(const Mesh& mesh, const std::string& path) {
    const size_t n = mesh.positions.size();
    if (n == 0 || mesh.indices.empty()) throw InputError(path, "cannot save an empty mesh");
    if (mesh.indices.size() % 3 != 0) throw InputError(path, "index count is not a multiple of 3");
    if (!mesh.normals.empty() && mesh.normals.size() != n) throw InputError(path, "normal count differs from vertex count");
    if (!mesh.uvs.empty() && mesh.uvs.size() != n) throw InputError(path, "uv count differs from vertex count");
    for (const glm::vec3& p : mesh.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw InputError(path, "vertex position is not finite");
    for (uint32_t i : mesh.indices)
        if (i >= n) throw InputError(path, "triangle index " + std::to_string(i) + " is out of range");
    for (const Primitive& prim : mesh.primitives) {
        if (uint64_t(prim.first_index) + prim.index_count > mesh.indices.size() || prim.first_index % 3 || prim.index_count % 3)
            throw InputError(path, "primitive index range is invalid");
        if (prim.material >= int(mesh.materials.size())) throw InputError(path, "primitive material is out of range");
    }
    for (const Material& m : mesh.materials)
        if (m.base_color_texture >= int(mesh.textures.size())) throw InputError(path, "material texture is out of range");
}

tinygltf::Model build_model(const Mesh& mesh) {
    tinygltf::Model model;
    model.asset.version = "2.0";
#ifdef RIGSTUDIO_VERSION
    model.asset.generator = "RigStudio " RIGSTUDIO_VERSION;
#else
    model.asset.generator = "RigStudio";
#endif
    GltfBuilder gltf(model);
    tinygltf::Node node;
    node.name = "body";
    node.mesh = add_gltf_mesh(gltf, mesh, "body");
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

}  // namespace

void save_glb(const Mesh& mesh, const std::string& path) {
    validate(mesh, path);
    const tinygltf::Model model = build_model(mesh);
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, false, true)) throw InputError(path, "glTF serialisation failed");
    write_file_atomic(path, stream.str());
}

}  // namespace rs
