// `rigstudio key PROJECT --clip NAME [--fps F] --frame N --pose POSE.json [--frame M --pose
//  P2.json ...] [--interpolation smooth|linear|stepped] --out OUT.rig.json`: sets keys from
// pose files headless, for batch work and tests. Each pose file's controls are keyed on its
// frame (every channel and attribute they have); the other controls keep their keys or rest.
// A clip the project lacks is made (24 fps unless --fps, its range the keyed frames); an
// existing clip's range grows to hold them. Bad input writes nothing.
#pragma once
#include <string>
#include <vector>

namespace rs {

int command_key(const std::vector<std::string>& argv);

}  // namespace rs
