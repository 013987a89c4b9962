// `rigstudio weights MESH --skeleton SKEL.json --out WEIGHTS.json`: automatic weights for any skeleton.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_weights(const std::vector<std::string>& argv);

}  // namespace rs
