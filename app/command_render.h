// `rigstudio render FILE --out IMAGE.png`: the widgets, the rig, a pose or a heat map drawn off-screen.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_render(const std::vector<std::string>& argv);

}  // namespace rs
