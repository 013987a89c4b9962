// Writing a mesh as a glTF 2.0 binary (.glb).
#pragma once
#include "core/mesh/mesh.h"

#include <string>

namespace rs {

// Writes `mesh` to `path` as one scene with one node holding one mesh: a primitive per
// Mesh::primitives entry (or one for all triangles), all sharing POSITION (with min/max), NORMAL
// and TEXCOORD_0 when present; indices as uint16 when they fit, else uint32; materials with
// baseColorFactor and embedded base colour textures. Writes PATH.tmp, then renames it over
// PATH, so a failure never leaves a half-written file. Throws InputError(path, reason) on an
// invalid mesh or a write failure.
void save_glb(const Mesh& mesh, const std::string& path);

}  // namespace rs
