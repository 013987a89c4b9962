// Reading Wavefront OBJ: `v`, `vt`, `vn` and `f` lines (other lines carry nothing to rig).
// A vertex per `v` line in file order; polygons fanned into triangles; a vertex's UV and normal
// are those its first face corner names.
#pragma once
#include "core/mesh/mesh.h"

#include <string>
#include <string_view>

namespace rs {

// The mesh in the file's frame, not validated (load_mesh does that). Throws InputError
// "PATH: line N: problem" for a number that is not one, an index out of range, a short face.
Mesh read_obj(std::string_view text, const std::string& path);

}  // namespace rs
