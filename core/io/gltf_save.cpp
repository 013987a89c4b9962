#include "core/io/gltf_save.h"

#include "core/io/input_error.h"

#include <tiny_gltf.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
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

// Builds the tinygltf model: one buffer (the GLB's BIN chunk) holding every array, each in its
// own 4-byte aligned buffer view.
class GltfBuilder {
public:
    explicit GltfBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

    // Appends raw bytes as a buffer view; target is ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER or 0.
    int add_view(const void* data, size_t bytes, int target) {
        std::vector<unsigned char>& buf = model_.buffers[0].data;
        buf.resize((buf.size() + 3) / 4 * 4, 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buf.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buf.insert(buf.end(), p, p + bytes);
        model_.bufferViews.push_back(view);
        return int(model_.bufferViews.size()) - 1;
    }

    int add_accessor(int view, size_t byte_offset, int component, int type, size_t count) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.byteOffset = byte_offset;
        a.componentType = component;
        a.type = type;
        a.count = count;
        model_.accessors.push_back(a);
        return int(model_.accessors.size()) - 1;
    }

    template <class Vec>
    int add_vertex_attribute(const std::vector<Vec>& values, int type) {
        const int view = add_view(values.data(), values.size() * sizeof(Vec), TINYGLTF_TARGET_ARRAY_BUFFER);
        return add_accessor(view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, type, values.size());
    }

private:
    tinygltf::Model& model_;
};

std::vector<double> bounds_values(glm::vec3 v) { return {double(v.x), double(v.y), double(v.z)}; }

// Index data as one view; returns it and the component type. glTF reserves the largest value of
// a type (primitive restart), so uint16 holds at most 65535 vertices (indices 0..65534).
std::pair<int, int> add_indices(GltfBuilder& gltf, const Mesh& mesh) {
    if (mesh.positions.size() <= 65535) {
        const std::vector<uint16_t> small(mesh.indices.begin(), mesh.indices.end());
        const int view = gltf.add_view(small.data(), small.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        return {view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
    }
    const int view = gltf.add_view(mesh.indices.data(), mesh.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return {view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT};
}

void add_materials(tinygltf::Model& model, GltfBuilder& gltf, const Mesh& mesh) {
    for (const Texture& t : mesh.textures) {
        tinygltf::Image image;
        image.name = t.name;
        image.mimeType = t.mime_type;
        image.bufferView = gltf.add_view(t.encoded.data(), t.encoded.size(), 0);
        model.images.push_back(image);
        tinygltf::Texture texture;
        texture.source = int(model.images.size()) - 1;
        model.textures.push_back(texture);
    }
    for (const Material& m : mesh.materials) {
        tinygltf::Material mat;
        mat.name = m.name;
        const glm::vec4 c = m.base_color;
        mat.pbrMetallicRoughness.baseColorFactor = {double(c.r), double(c.g), double(c.b), double(c.a)};
        mat.pbrMetallicRoughness.metallicFactor = 0.0;  // characters are dielectric
        mat.pbrMetallicRoughness.roughnessFactor = 0.8;
        mat.pbrMetallicRoughness.baseColorTexture.index = m.base_color_texture;
        if (c.a < 1.0f) mat.alphaMode = "BLEND";
        model.materials.push_back(mat);
    }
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

    std::map<std::string, int> attributes;
    attributes["POSITION"] = gltf.add_vertex_attribute(mesh.positions, TINYGLTF_TYPE_VEC3);
    const Bounds box = compute_bounds(mesh);
    model.accessors.back().minValues = bounds_values(box.min);
    model.accessors.back().maxValues = bounds_values(box.max);
    if (!mesh.normals.empty()) attributes["NORMAL"] = gltf.add_vertex_attribute(mesh.normals, TINYGLTF_TYPE_VEC3);
    if (!mesh.uvs.empty()) attributes["TEXCOORD_0"] = gltf.add_vertex_attribute(mesh.uvs, TINYGLTF_TYPE_VEC2);

    const auto [index_view, index_type] = add_indices(gltf, mesh);
    const size_t index_size = index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 4;
    std::vector<Primitive> prims = mesh.primitives;
    if (prims.empty()) prims.push_back({0, uint32_t(mesh.indices.size()), -1});

    tinygltf::Mesh out;
    out.name = "body";
    for (const Primitive& p : prims) {
        tinygltf::Primitive prim;
        prim.attributes = attributes;
        prim.indices = gltf.add_accessor(index_view, p.first_index * index_size, index_type, TINYGLTF_TYPE_SCALAR, p.index_count);
        prim.material = p.material;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        out.primitives.push_back(prim);
    }
    model.meshes.push_back(out);
    add_materials(model, gltf, mesh);

    tinygltf::Node node;
    node.name = "body";
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

// Writes bytes to PATH.tmp and renames it over PATH.
void write_atomically(const std::string& path, const std::string& bytes) {
    const std::string tmp = path + ".tmp";
    auto fail = [&](const std::string& what) {
        const std::string reason = what + (errno ? std::string(": ") + std::strerror(errno) : std::string());
        std::remove(tmp.c_str());
        throw InputError(path, reason);
    };
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) fail("cannot create " + tmp);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        out.close();
        if (!out) fail("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename " + tmp);
}

}  // namespace

void save_glb(const Mesh& mesh, const std::string& path) {
    validate(mesh, path);
    const tinygltf::Model model = build_model(mesh);
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, false, true)) throw InputError(path, "glTF serialisation failed");
    write_atomically(path, stream.str());
}

}  // namespace rs
