// Collada files checked before Assimp 5.2 reads them (see assimp_precheck.h): element depth, the
// node graph of nodes and <instance_node>s, accessors against their arrays, <polylist> sizes,
// <p> lists of integers, and a skin's <vertex_weights> indices, all of which Assimp uses unchecked.
#pragma once
#include <string>
#include <string_view>

namespace rs {

// Throws InputError(path, ...) for what Assimp cannot be trusted with.
void check_collada(std::string_view text, const std::string& path);

}  // namespace rs
