// The skin of a file Assimp reads (FBX, Collada...), set aside by read_assimp as glTF's is by
// read_gltf, read back in the same form as read_gltf_skin's: the bones, their parents, inverse
// bind matrices and node transforms in RigStudio's frame, and the weights per vertex in
// read_assimp's vertex order. For comparing with the weights an artist made in another tool.
#pragma once
#include "core/io/gltf_load.h"

#include <string>

namespace rs {

// Bones in the order the meshes first name them. `nodes`: each bone's node transform, a root
// bone's including everything above it (so gltf_joint_world gives the bind-pose world). Clips
// are not read. Throws InputError(path, ...) when unreadable or without bones.
GltfSkin read_assimp_skin(const std::string& path, bool file_axes = true);

}  // namespace rs
