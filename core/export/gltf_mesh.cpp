#include "core/export/gltf_mesh.h"

#include <cmath>

namespace rs {

namespace {

// Normals as the validator wants them, unit length: a broken one becomes +Y; unit ones are
// kept bit for bit.
std::vector<glm::vec3> unit_normals(const std::vector<glm::vec3>& normals) {
    std::vector<glm::vec3> out;
    out.reserve(normals.size());
    for (const glm::vec3& n : normals) {
        const double len = glm::length(glm::dvec3(n));
        if (std::fabs(len - 1.0) < 1e-6) out.push_back(n);
        else out.push_back(len > 1e-12 && std::isfinite(len) ? glm::vec3(glm::dvec3(n) / len) : glm::vec3(0, 1, 0));
    }
    return out;
}

std::string image_mime(const Texture& t) {
    if (!t.mime_type.empty()) return t.mime_type;
    const auto& b = t.encoded;
    if (b.size() > 4 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image/png";
    if (b.size() > 3 && b[0] == 0xFF && b[1] == 0xD8) return "image/jpeg";
    return "";
}

void add_materials(GltfBuilder& gltf, const Mesh& mesh) {
    tinygltf::Model& model = gltf.model();
    for (const Texture& t : mesh.textures) {
        tinygltf::Image image;
        image.name = t.name;
        image.mimeType = image_mime(t);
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

std::vector<double> dvec(const glm::vec3& v) { return {double(v.x), double(v.y), double(v.z)}; }

}  // namespace

int add_gltf_mesh(GltfBuilder& gltf, const Mesh& mesh, const std::string& name, const std::map<std::string, int>& extra_attributes) {
    std::map<std::string, int> attributes = extra_attributes;
    attributes["POSITION"] = gltf.add_array(mesh.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    const Bounds box = compute_bounds(mesh);
    tinygltf::Accessor& position = gltf.model().accessors.back();
    position.minValues = dvec(box.min);
    position.maxValues = dvec(box.max);
    if (!mesh.normals.empty())
        attributes["NORMAL"] = gltf.add_array(unit_normals(mesh.normals), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (!mesh.uvs.empty())
        attributes["TEXCOORD_0"] = gltf.add_array(mesh.uvs, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);

    // Indices in one view; uint16 holds at most 65535 vertices (glTF reserves 65535 for restart).
    const bool small = mesh.positions.size() <= 65535;
    const int index_type = small ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    const size_t index_size = small ? 2 : 4;
    const std::vector<uint16_t> short_indices = small ? std::vector<uint16_t>(mesh.indices.begin(), mesh.indices.end()) : std::vector<uint16_t>();
    const int index_view = small ? gltf.add_view(short_indices.data(), short_indices.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
                                 : gltf.add_view(mesh.indices.data(), mesh.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

    std::vector<Primitive> prims = mesh.primitives;
    if (prims.empty()) prims.push_back({0, uint32_t(mesh.indices.size()), -1});
    tinygltf::Mesh out;
    out.name = name;
    for (const Primitive& p : prims) {
        if (p.index_count == 0) continue;  // an empty primitive is invalid glTF
        tinygltf::Primitive prim;
        prim.attributes = attributes;
        prim.indices = gltf.add_accessor(index_view, p.first_index * index_size, index_type, TINYGLTF_TYPE_SCALAR, p.index_count);
        prim.material = p.material;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        out.primitives.push_back(prim);
    }
    gltf.model().meshes.push_back(out);
    add_materials(gltf, mesh);
    return int(gltf.model().meshes.size()) - 1;
}

}  // namespace rs
