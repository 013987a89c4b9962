// Reading STL, binary and ASCII. A binary file is one whose size is exactly 84 + 50 x its
// triangle count; anything else must be ASCII ("solid ... facet ... vertex x y z ..."). STL
// repeats each corner per triangle: corners at bit-identical positions become one vertex.
#pragma once
#include "core/mesh/mesh.h"

#include <string>
#include <string_view>

namespace rs {

// The mesh in the file's frame, not validated (load_mesh does that). Throws InputError.
Mesh read_stl(std::string_view bytes, const std::string& path);

}  // namespace rs
