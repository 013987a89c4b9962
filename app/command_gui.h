// `rigstudio [FILE]`: the app window on a mesh, a project or the bundled sample.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_gui(const std::vector<std::string>& argv);

}  // namespace rs
