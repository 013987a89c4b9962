// `rigstudio pose FILE --pose POSE.json [--mirror] [--blend PERCENT] [--add-to-library NAME]
//  --out POSED.rig.json`: applies a pose file to a project (or a mesh) headless and saves the
// project with it as the current pose.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_pose(const std::vector<std::string>& argv);

}  // namespace rs
