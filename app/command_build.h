// `rigstudio build FILE`: builds the rig headless, prints the guide checks, saves, reports, exports.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_build(const std::vector<std::string>& argv);

}  // namespace rs
