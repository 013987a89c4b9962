// Loading a character mesh from glTF 2.0 (.gltf, .glb), OBJ, PLY, OFF or STL (RigStudio's own
// readers: obj_load, ply_load, off_load, stl_load), or FBX, Collada, 3DS, .x and .blend (Assimp:
// assimp_load). Every problem is an InputError naming the
// file; no count, index or length in a file is used before it is checked.
#pragma once
#include "core/mesh/axes.h"
#include "core/mesh/mesh.h"

#include <string>

namespace rs {

// Loads, rotates into RigStudio's frame by `axes`, validates, and fills normals if missing. For
// FBX and Collada, default `axes` (+Z front, +Y up) mean the file's own axes decide; others
// replace them.
Mesh load_mesh(const std::string& path, const Axes& axes = {});

// Throws InputError for a mesh no tool should accept: no triangles, indices out of range,
// NaN or infinite coordinates.
void validate_mesh(const Mesh& mesh, const std::string& path);

bool is_mesh_extension(const std::string& path);  // .gltf .glb .obj .ply .off .stl .fbx .dae .3ds .x .blend
// .obj .ply .off .stl: formats with no up axis of their own (glTF is +Y up by definition, FBX
// and Collada say theirs in the header).
bool lacks_up_axis(const std::string& path);

}  // namespace rs
