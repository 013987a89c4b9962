// Reading glTF 2.0 (.gltf, .glb): the mesh of every triangle primitive of the default scene
// with node transforms applied (a skinned file in its bind pose), the project a RigStudio export
// carries, and the file's skin: the joints (names, hierarchy, inverse bind matrices, node
// transforms), the per-vertex weights in the vertex order read_gltf gives the mesh, and the
// animations' first keys. The skin is used to check RigStudio's own exports round-trip, and to
// compare with the weights an artist made in another tool.
#pragma once
#include "core/mesh/mesh.h"
#include "core/mesh/vertex_weights.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

namespace rs {

// The mesh in the file's frame, not validated (load_mesh does that). Throws InputError.
Mesh read_gltf(const std::string& path);

// The project a RigStudio export carries (the JSON text of asset.extras.rigstudio), or "" when
// the file has none or cannot be read (load_mesh then names the problem).
std::string read_gltf_project_extras(const std::string& path);

struct GltfJointPose {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    glm::mat4 matrix() const;  // T * R * S
};

struct GltfClip {
    std::string name;
    std::vector<GltfJointPose> joints;  // per skin joint: its value at the first key (the node's own when not animated)
};

struct GltfSkin {
    std::vector<std::string> names;       // per joint, in the skin's order
    std::vector<int> parents;             // per joint: its parent joint, -1 when its parent is not a joint
    std::vector<glm::mat4> inverse_bind;  // per joint (identity when the file has none)
    std::vector<GltfJointPose> nodes;     // per joint: the node's transform as in the file
    int skeleton = -1;                    // the skin's skeleton root as a joint index, -1 when unset or not a joint
    glm::mat4 mesh_world{1.0f};           // the world matrix of the first mesh node it skins: read_gltf's
                                          // frame, where a joint's bind pose is mesh_world * inverse(inverse_bind)
    SkinWeights weights;                  // per read_gltf vertex, bones = joint indices; 4 or 8 slots:
                                          // meshes of every skin over the same joints, an unskinned
                                          // mesh under a joint weighted 1 to it (it moves with the
                                          // joint), other vertices joint 0, weight 0
    std::vector<GltfClip> clips;          // every animation
};

// The first skin of the file (with the weights of the skins over the same joints). Throws
// InputError(path, problem) when unreadable or without a skin.
GltfSkin read_gltf_skin(const std::string& path);

// World matrices per joint from the node transforms (`pose`, e.g. a clip's) and the parents.
std::vector<glm::mat4> gltf_joint_world(const GltfSkin& skin, const std::vector<GltfJointPose>& pose);

}  // namespace rs
