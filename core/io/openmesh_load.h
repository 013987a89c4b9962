// Reading OBJ, PLY, OFF and STL through OpenMesh's reader: polygons split into triangles,
// the file's vertex order kept.
#pragma once
#include "core/mesh/mesh.h"

#include <string>

namespace rs {

// The mesh in the file's frame, not validated (load_mesh does that). Throws InputError.
Mesh read_with_openmesh(const std::string& path);

}  // namespace rs
