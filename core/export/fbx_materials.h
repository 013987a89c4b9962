// A mesh's materials as FBX carries them: per triangle a material index (the geometry's
// LayerElementMaterial, ByPolygon), one Material per mesh material connected to the mesh Model
// in that order (DiffuseColor = the base colour, TransparencyFactor and Opacity from its alpha),
// and each texture embedded once: a Video holding the image file's bytes as Content, and a
// Texture on the material's DiffuseColor.
#pragma once
#include "core/export/fbx_objects.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace rs {

// Per triangle, its material's index among the mesh Model's materials; `count` is how many
// there are: the mesh's, and a default one last when a triangle has none.
std::vector<int32_t> fbx_triangle_materials(const Mesh& mesh, size_t* count);

// The `count` materials (as fbx_triangle_materials counted them) and their textures, connected
// to the mesh Model `model`.
void add_fbx_materials(FbxObjects& objects, const Mesh& mesh, size_t count, int64_t model);

}  // namespace rs
