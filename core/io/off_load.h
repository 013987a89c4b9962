// Reading OFF (Object File Format, ASCII; the ST, C and N variants): a header line "OFF" with
// the counts "vertices faces edges", one vertex per line (its first three numbers), one face per
// line ("n i1 ... in", colours after it ignored), '#' comments. Polygons fanned into triangles.
#pragma once
#include "core/mesh/mesh.h"

#include <string>
#include <string_view>

namespace rs {

// The mesh in the file's frame, not validated (load_mesh does that). Throws InputError
// "PATH: line N: problem"; counts are checked against the file's size before use.
Mesh read_off(std::string_view text, const std::string& path);

}  // namespace rs
