// Assimp's import of a file, shared by the mesh reader (assimp_load) and the skin reader
// (assimp_skin): the pre-checks, the importer's settings, the file's frame, and the walk over the
// meshes of the node tree in the one order both give their vertices in.
#pragma once
#include <assimp/scene.h>
#include <glm/glm.hpp>

#include <functional>
#include <memory>
#include <string>

namespace Assimp {
class Importer;
}

namespace rs {

struct AssimpScene {
    std::shared_ptr<Assimp::Importer> importer;  // owns `scene`
    const aiScene* scene = nullptr;
    glm::mat3 frame{1.0f};  // the file's coordinates to metres in RigStudio's axes (assimp_frame.h)
};

// `ext` lower-case with its dot: ".fbx" ".dae" ".3ds" ".x" ".blend".
bool is_assimp_extension(const std::string& ext);

// Throws InputError(path, ...) with Assimp's own message as the reason.
AssimpScene import_assimp(const std::string& path, bool file_axes);

glm::mat4 to_glm(const aiMatrix4x4& m);

// Each triangle mesh of each node, depth first in the file's order, with the matrix taking the
// mesh's coordinates to RigStudio's frame (the frame times the node's world transform).
void for_each_mesh(const AssimpScene& s, const std::string& path, const std::function<void(const aiMesh&, const glm::mat4&)>& visit);

}  // namespace rs
