// Reading PLY (ASCII, binary little- and big-endian): the `vertex` element's x, y, z (and
// nx, ny, nz and u, v / s, t when present) and the `face` element's vertex_indices list,
// polygons fanned into triangles. Other elements and properties are read past.
#pragma once
#include "core/mesh/mesh.h"

#include <string>
#include <string_view>

namespace rs {

// The mesh in the file's frame, not validated (load_mesh does that). Every count, list size and
// index is checked against the bytes the file has before it is used. Throws InputError
// ("PATH: line N: ..." in the header and ASCII data, "PATH: vertex 12: ..." in binary data).
Mesh read_ply(std::string_view bytes, const std::string& path);

}  // namespace rs
