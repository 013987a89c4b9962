// Reading the formats Assimp reads well (FBX, Collada, 3DS, DirectX .x, old .blend): every
// triangle of every mesh node with its node transforms applied (a skinned file in its bind pose,
// its skeleton set aside as glTF's is), normals, UVs, materials and embedded textures, one vertex
// per polygon corner in the file's own order (nothing is joined or reordered).
#pragma once
#include "core/io/assimp_scene.h"
#include "core/mesh/mesh.h"

#include <string>

namespace rs {

// The mesh in metres (the file's own unit: FBX UnitScaleFactor, Collada <unit>). With
// `file_axes` the file's own axes (FBX UpAxis/FrontAxis/CoordAxis, Collada <up_axis>) turn it
// into RigStudio's frame; without, the axes stay the file's, for load_mesh's --up and --front.
// Not validated (load_mesh does that). Throws InputError with Assimp's own message as the reason.
Mesh read_assimp(const std::string& path, bool file_axes);

}  // namespace rs
