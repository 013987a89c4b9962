// No post-process that joins, splits or reorders vertices is asked of Assimp: Triangulate keeps
// the vertices (it only re-indexes faces), SortByPType only drops points and lines.
#include "core/io/assimp_scene.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/io/assimp_frame.h"
#include "core/io/assimp_precheck.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

namespace rs {

namespace {

constexpr int kMaxNodeDepth = 1000;  // far past any character's hierarchy; bounds the recursion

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

void visit(const aiScene& scene, const aiNode* node, const glm::mat4& parent, int depth, const std::string& path,
           const std::function<void(const aiMesh&, const glm::mat4&)>& on_mesh) {
    if (depth > kMaxNodeDepth) throw InputError(path, "the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    const glm::mat4 world = parent * to_glm(node->mTransformation);
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        if (node->mMeshes[i] >= scene.mNumMeshes || !scene.mMeshes[node->mMeshes[i]])
            throw InputError(path, std::string("node '") + node->mName.C_Str() + "' uses a mesh that does not exist");
        const aiMesh& m = *scene.mMeshes[node->mMeshes[i]];
        if ((m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) && m.mVertices && m.mNumVertices > 0) on_mesh(m, world);
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        if (node->mChildren[c]) visit(scene, node->mChildren[c], world, depth + 1, path, on_mesh);
}

}  // namespace

bool is_assimp_extension(const std::string& ext) {
    for (const Format& f : kFormats)
        if (ext == f.ext) return true;
    return false;
}

glm::mat4 to_glm(const aiMatrix4x4& m) {  // Assimp's matrices are row-major, glm's column-major
    return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4);
}

AssimpScene import_assimp(const std::string& path, bool file_axes) {
    auto importer = std::make_shared<Assimp::Importer>();
    importer->SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, false);  // only the bind pose is used
    importer->SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);   // a skeleton is not a surface
    importer->SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !file_axes);
    importer->SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const std::string ext = lower_extension(path);
    const std::string bytes = read_text_file(path);
    precheck_for_assimp(bytes, ext, path);
    // From memory: the file is read once, and nothing beside it is opened by Assimp.
    const aiScene* scene = importer->ReadFileFromMemory(bytes.data(), bytes.size(),
                                                        aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure,
                                                        ext.c_str() + 1);
    if (!scene || !scene->mRootNode)
        throw InputError(path, "not a readable " + format_name(ext) + " file (" + one_line_reason(importer->GetErrorString()) + ")");
    return {importer, scene, file_frame(scene->mMetaData, file_axes, path)};
}

void for_each_mesh(const AssimpScene& s, const std::string& path, const std::function<void(const aiMesh&, const glm::mat4&)>& on_mesh) {
    const glm::mat4 frame(s.frame);
    visit(*s.scene, s.scene->mRootNode, frame, 0, path, on_mesh);
}

}  // namespace rs
