// Assimp's scene (assimp_scene.h), walked as the glTF reader walks its nodes: each mesh a node
// holds is read with the node's world transform and the file's frame applied.
#include "core/io/assimp_load.h"

#include "core/base/input_error.h"
#include "core/io/assimp_scene.h"

#include <assimp/scene.h>

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

namespace rs {

namespace {

constexpr size_t kMaxElements = size_t(1) << 25;  // as for glTF: 32M vertices or triangle corners
constexpr uintmax_t kMaxTextureBytes = uintmax_t(1) << 28;

// PNG and JPEG are what a glTF export can carry; anything else is left out.
std::string image_mime(const uint8_t* bytes, size_t size) {
    if (size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
    if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return "image/jpeg";
    return "";
}

struct AssimpReader {
    const aiScene& scene;
    const std::string& path;
    Mesh mesh;
    bool missing_normals = false, any_uvs = false;
    std::map<std::string, int> texture_of_path{};

    void read_mesh(const aiMesh& m, const glm::mat4& to_rs) {
        if (mesh.positions.size() + m.mNumVertices > kMaxElements) throw InputError(path, "the scene has more than 32M vertices");
        if (mesh.indices.size() + size_t(m.mNumFaces) * 3 > kMaxElements) throw InputError(path, "the scene has more than 32M triangle corners");
        const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(to_rs));
        const uint32_t base = uint32_t(mesh.positions.size());
        for (unsigned v = 0; v < m.mNumVertices; ++v) {
            const aiVector3D& p = m.mVertices[v];
            mesh.positions.push_back(glm::vec3(to_rs * glm::vec4(p.x, p.y, p.z, 1.0f)));
        }
        read_normals(m, normal_matrix);
        read_uvs(m, base);
        Primitive out{uint32_t(mesh.indices.size()), 0, -1};
        if (m.mMaterialIndex < scene.mNumMaterials) out.material = int(m.mMaterialIndex);
        const bool flip = glm::determinant(glm::mat3(to_rs)) < 0.0f;  // a mirroring transform: keep CCW outward
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices != 3 || !face.mIndices) continue;
            for (int k = 0; k < 3; ++k)
                if (face.mIndices[k] >= m.mNumVertices)
                    throw InputError(path, std::string("mesh '") + m.mName.C_Str() + "' face " + std::to_string(f) + " uses vertex " +
                                               std::to_string(face.mIndices[k]) + " of " + std::to_string(m.mNumVertices));
            mesh.indices.push_back(base + face.mIndices[0]);
            mesh.indices.push_back(base + face.mIndices[flip ? 2 : 1]);
            mesh.indices.push_back(base + face.mIndices[flip ? 1 : 2]);
        }
        out.index_count = uint32_t(mesh.indices.size()) - out.first_index;
        if (out.index_count) mesh.primitives.push_back(out);
    }

    // Normals are all-or-nothing across meshes, as in the glTF reader: a gap means load_mesh
    // computes them all.
    void read_normals(const aiMesh& m, const glm::mat3& normal_matrix) {
        if (!m.mNormals) missing_normals = true;
        if (missing_normals) return;
        for (unsigned v = 0; v < m.mNumVertices; ++v) {
            const glm::vec3 n = normal_matrix * glm::vec3(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z);
            const float len = glm::length(n);
            mesh.normals.push_back(std::isfinite(len) && len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f));
        }
    }

    // Assimp's UVs have their origin at the bottom left, glTF's (RigStudio's) at the top left.
    void read_uvs(const aiMesh& m, uint32_t base) {
        mesh.uvs.resize(base, glm::vec2(0.0f));
        const aiVector3D* uv = m.mTextureCoords[0];
        any_uvs = any_uvs || uv;
        for (unsigned v = 0; v < m.mNumVertices; ++v) mesh.uvs.push_back(uv ? glm::vec2(uv[v].x, 1.0f - uv[v].y) : glm::vec2(0.0f));
    }

    void read_materials() {
        for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
            const aiMaterial* m = scene.mMaterials[i];
            Material out;
            if (!m) {
                mesh.materials.push_back(out);
                continue;
            }
            aiString name;
            if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
            aiColor4D color;
            float opacity = 1.0f;
            if (m->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS) {
                out.base_color = glm::vec4(color.r, color.g, color.b, color.a);
            } else if (m->Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
                if (m->Get(AI_MATKEY_OPACITY, opacity) != AI_SUCCESS) opacity = 1.0f;
                out.base_color = glm::vec4(color.r, color.g, color.b, opacity);
            }
            for (int c = 0; c < 4; ++c)  // a file's colour is its word: keep it a colour
                out.base_color[c] = std::isfinite(out.base_color[c]) ? std::clamp(out.base_color[c], 0.0f, 1.0f) : 1.0f;
            aiString texture;
            if (m->GetTexture(aiTextureType_BASE_COLOR, 0, &texture) == AI_SUCCESS ||
                m->GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS)
                out.base_color_texture = texture_index(texture.C_Str());
            mesh.materials.push_back(out);
        }
    }

    // An embedded texture ("*0" or its file name), else a PNG or JPEG file beside the model.
    int texture_index(const std::string& name) {
        if (const auto known = texture_of_path.find(name); known != texture_of_path.end()) return known->second;
        std::vector<uint8_t> bytes;
        if (const aiTexture* t = scene.GetEmbeddedTexture(name.c_str())) {
            if (t->mHeight == 0 && t->pcData && t->mWidth > 0) {  // compressed: mWidth is its size in bytes
                const auto* data = reinterpret_cast<const uint8_t*>(t->pcData);
                bytes.assign(data, data + t->mWidth);
            }
        } else {
            bytes = external_image(name);
        }
        const std::string mime = image_mime(bytes.data(), bytes.size());
        int index = -1;
        if (!mime.empty()) {
            index = int(mesh.textures.size());
            std::string file = name;
            std::replace(file.begin(), file.end(), '\\', '/');
            mesh.textures.push_back({std::filesystem::path(file).stem().string(), mime, std::move(bytes)});
        }
        texture_of_path[name] = index;
        return index;
    }

    std::vector<uint8_t> external_image(std::string name) const {
        std::replace(name.begin(), name.end(), '\\', '/');
        std::filesystem::path file(name);
        if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
        std::error_code ec;
        if (name.empty() || !std::filesystem::is_regular_file(file, ec) || std::filesystem::file_size(file, ec) > kMaxTextureBytes || ec)
            return {};
        std::ifstream in(file, std::ios::binary);
        return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
};

}  // namespace

Mesh read_assimp(const std::string& path, bool file_axes) {
    const AssimpScene imported = import_assimp(path, file_axes);
    AssimpReader reader{*imported.scene, path, {}};
    reader.read_materials();
    for_each_mesh(imported, path, [&](const aiMesh& m, const glm::mat4& to_rs) { reader.read_mesh(m, to_rs); });
    if (reader.missing_normals) reader.mesh.normals.clear();
    if (!reader.any_uvs) reader.mesh.uvs.clear();
    return std::move(reader.mesh);
}

}  // namespace rs
