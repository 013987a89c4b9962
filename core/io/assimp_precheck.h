// What must be checked before Assimp 5.2 sees a file, because it crashes or hangs instead of
// refusing (found by tests/fuzz and by hand):
// - it recurses once per nesting level (FBX records and ASCII scopes, Collada's XML elements,
//   .x's braces), so a file nested some 100,000 deep overflows the stack: refused past a depth
//   no character file reaches;
// - it recurses once per level of the node tree too: an FBX chain of 10,000 Models overflows it
//   (3,000 does not), so an FBX holds at most kMaxAssimpModels; a Collada <instance_node> cycle
//   never ends, a long chain overflows, a doubling at every level explodes: refused;
// - its Collada reader loops forever, growing memory, on a <p> index list holding anything but
//   integers ("1e300", "1.5", "x"): refused.
#pragma once
#include <string>
#include <string_view>

namespace rs {

constexpr int kMaxAssimpNesting = 256;   // character files nest under 20 (XML: a 150-joint chain)
constexpr int kMaxAssimpModels = 2000;  // a character's bones and meshes, many times over

// Throws InputError(path, ...) for what Assimp cannot be trusted with. `ext` lower-case with its dot.
void precheck_for_assimp(std::string_view bytes, const std::string& ext, const std::string& path);

}  // namespace rs
