// The mesh part of a glTF file, shared by save_glb (a plain mesh) and the rigged export:
// positions with their bounds, unit normals, UVs, any extra vertex attributes (the skin's
// JOINTS_n and WEIGHTS_n), the indices in one view (16-bit when they fit), one primitive per
// material range, and the materials with their embedded textures.
#pragma once
#include "core/export/gltf_builder.h"
#include "core/mesh/mesh.h"

#include <map>
#include <string>

namespace rs {

// Appends the mesh (named `name`) and its materials; returns the mesh index.
int add_gltf_mesh(GltfBuilder& gltf, const Mesh& mesh, const std::string& name,
                  const std::map<std::string, int>& extra_attributes = {});

}  // namespace rs
