// `rigstudio widgets FILE --out WIDGETS.json`: the placed widgets of a mesh or project.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_widgets(const std::vector<std::string>& argv);

}  // namespace rs
