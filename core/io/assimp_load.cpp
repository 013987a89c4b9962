// Assimp's scene, walked as the glTF reader walks its nodes: each mesh a node holds is read with
// the node's world transform and the file's frame (assimp_frame.h) applied. No post-process that
// joins, splits or reorders vertices is asked for: Triangulate keeps the vertices (it only
// re-indexes faces), SortByPType only drops points and lines.
#include "core/io/assimp_load.h"

#include "core/base/input_error.h"
#include "core/base/atomic_write.h"
#include "core/io/assimp_frame.h"
#include "core/io/assimp_precheck.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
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

constexpr int kMaxNodeDepth = 1000;               // far past any character's hierarchy; bounds the recursion
constexpr size_t kMaxElements = size_t(1) << 25;  // as for glTF: 32M vertices or triangle corners
constexpr uintmax_t kMaxTextureBytes = uintmax_t(1) << 28;

struct Format {
    const char* ext;
    const char* name;
};
constexpr Format kFormats[] = {{".fbx", "FBX"}, {".dae", "Collada"}, {".3ds", "3DS"}, {".x", "DirectX"}, {".blend", "Blender"}};

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::string format_name(const std::string& ext) {
    for (const Format& f : kFormats)
        if (ext == f.ext) return f.name;
    return "mesh";
}

// Assimp's message as one short line (some quote a token or a path).
std::string one_line_reason(const char* text) {
    std::string s = text && *text ? text : "unknown error";
    for (char& c : s)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.size() > 160 ? s.substr(0, 160) + "..." : s;
}

glm::mat4 to_glm(const aiMatrix4x4& m) {  // Assimp's matrices are row-major, glm's column-major
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4);
}

// PNG and JPEG are what a glTF export can carry; anything else is left out.
std::string image_mime(const uint8_t* bytes, size_t size) {
    if (size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
    if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return "image/jpeg";
    return "";
}

struct AssimpReader {
    const aiScene& scene;
    const std::string& path;
    glm::mat3 frame;
    Mesh mesh;
    bool missing_normals = false, any_uvs = false;
    std::map<std::string, int> texture_of_path{};

    void visit(const aiNode* node, const glm::mat4& parent, int depth) {
        if (depth > kMaxNodeDepth) throw InputError(path, "the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
        const glm::mat4 world = parent * to_glm(node->mTransformation);
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            if (node->mMeshes[i] >= scene.mNumMeshes || !scene.mMeshes[node->mMeshes[i]])
                throw InputError(path, std::string("node '") + node->mName.C_Str() + "' uses a mesh that does not exist");
            read_mesh(*scene.mMeshes[node->mMeshes[i]], world);
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c)
            if (node->mChildren[c]) visit(node->mChildren[c], world, depth + 1);
    }

    void read_mesh(const aiMesh& m, const glm::mat4& world) {
        if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !m.mVertices || m.mNumVertices == 0) return;
        if (mesh.positions.size() + m.mNumVertices > kMaxElements) throw InputError(path, "the scene has more than 32M vertices");
        if (mesh.indices.size() + size_t(m.mNumFaces) * 3 > kMaxElements) throw InputError(path, "the scene has more than 32M triangle corners");
        const glm::mat4 to_rs = glm::mat4(frame) * world;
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

bool is_assimp_extension(const std::string& ext) {
    for (const Format& f : kFormats)
        if (ext == f.ext) return true;
    return false;
}

Mesh read_assimp(const std::string& path, bool file_axes) {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, false);  // only the bind pose is used
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);   // a skeleton is not a surface
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !file_axes);
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const std::string ext = lower_extension(path);
    const std::string bytes = read_text_file(path);
    precheck_for_assimp(bytes, ext, path);
    // From memory: the file is read once, and nothing beside it is opened by Assimp.
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                       aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure,
                                                       ext.c_str() + 1);
    if (!scene || !scene->mRootNode)
        throw InputError(path, "not a readable " + format_name(ext) + " file (" + one_line_reason(importer.GetErrorString()) + ")");
    AssimpReader reader{*scene, path, file_frame(scene->mMetaData, file_axes, path), {}};
    reader.read_materials();
    reader.visit(scene->mRootNode, glm::mat4(1.0f), 0);
    if (reader.missing_normals) reader.mesh.normals.clear();
    if (!reader.any_uvs) reader.mesh.uvs.clear();
    return std::move(reader.mesh);
}

}  // namespace rs
