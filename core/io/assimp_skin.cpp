#include "core/io/assimp_skin.h"

#include "core/base/input_error.h"
#include "core/io/assimp_scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <map>
#include <numeric>

namespace rs {

namespace {

GltfJointPose decompose(const glm::mat4& m) {  // T * R * S, as glTF's node_pose does a matrix
    GltfJointPose p;
    p.translation = glm::vec3(m[3]);
    for (int c = 0; c < 3; ++c) p.scale[c] = glm::length(glm::vec3(m[c]));
    const glm::mat3 r(glm::vec3(m[0]) / p.scale[0], glm::vec3(m[1]) / p.scale[1], glm::vec3(m[2]) / p.scale[2]);
    p.rotation = glm::normalize(glm::quat_cast(r));
    return p;
}

// Every node by name, with its world matrix in RigStudio's frame.
void index_nodes(const aiNode* node, const glm::mat4& parent, std::map<std::string, std::pair<const aiNode*, glm::mat4>>& out, int depth) {
    if (depth > 1000) return;  // for_each_mesh has refused such a tree already
    const glm::mat4 world = parent * to_glm(node->mTransformation);
    out.emplace(node->mName.C_Str(), std::make_pair(node, world));
    for (unsigned c = 0; c < node->mNumChildren; ++c)
        if (node->mChildren[c]) index_nodes(node->mChildren[c], world, out, depth + 1);
}

}  // namespace

GltfSkin read_assimp_skin(const std::string& path, bool file_axes) {
    const AssimpScene imported = import_assimp(path, file_axes);
    GltfSkin skin;
    std::map<std::string, int> joint_of_name;
    std::vector<std::vector<std::pair<float, int>>> influences;  // per vertex: (weight, joint)
    for_each_mesh(imported, path, [&](const aiMesh& m, const glm::mat4& to_rs) {
        const size_t base = influences.size();
        influences.resize(base + m.mNumVertices);
        for (unsigned b = 0; b < m.mNumBones; ++b) {
            const aiBone* bone = m.mBones[b];
            if (!bone) continue;
            const auto [it, added] = joint_of_name.emplace(bone->mName.C_Str(), int(skin.names.size()));
            if (added) {
                skin.names.push_back(bone->mName.C_Str());
                // The offset matrix takes the mesh's coordinates to the bone's: composed with the
                // inverse of mesh-to-RigStudio, it takes RigStudio's bind pose to the bone's.
                skin.inverse_bind.push_back(to_glm(bone->mOffsetMatrix) * glm::inverse(to_rs));
            }
            for (unsigned w = 0; w < bone->mNumWeights && bone->mWeights; ++w)
                if (bone->mWeights[w].mVertexId < m.mNumVertices && bone->mWeights[w].mWeight > 0.0f)
                    influences[base + bone->mWeights[w].mVertexId].push_back({bone->mWeights[w].mWeight, it->second});
        }
    });
    if (skin.names.empty()) throw InputError(path, "the file has no skin");
    std::map<std::string, std::pair<const aiNode*, glm::mat4>> nodes;
    index_nodes(imported.scene->mRootNode, glm::mat4(imported.frame), nodes, 0);
    for (const std::string& name : skin.names) {
        const auto found = nodes.find(name);
        int parent = -1;
        glm::mat4 local = found == nodes.end() ? glm::inverse(skin.inverse_bind[skin.parents.size()]) : found->second.second;
        if (found != nodes.end())
            for (const aiNode* up = found->second.first->mParent; up && parent < 0; up = up->mParent)
                if (const auto j = joint_of_name.find(up->mName.C_Str()); j != joint_of_name.end()) {
                    parent = j->second;
                    local = glm::inverse(nodes.at(up->mName.C_Str()).second) * found->second.second;
                }
        skin.parents.push_back(parent);
        skin.nodes.push_back(decompose(local));
    }
    const size_t most = std::accumulate(influences.begin(), influences.end(), size_t(0), [](size_t n, const auto& v) { return std::max(n, v.size()); });
    skin.weights.slots = most > 4 ? 8 : 4;
    for (auto& v : influences) {  // the heaviest first, as many as the slots hold
        std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        v.resize(size_t(skin.weights.slots), {0.0f, 0});
        for (const auto& [weight, joint] : v) {
            skin.weights.bones.push_back(uint16_t(joint));
            skin.weights.weights.push_back(weight);
        }
    }
    return skin;
}

}  // namespace rs
