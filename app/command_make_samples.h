// `rigstudio make-samples --out DIR`: regenerates the bundled sample characters.
#pragma once
#include <string>
#include <vector>

namespace rs {

// Writes biped.glb and quadruped.glb into out_dir (created if missing) and prints each file's
// vertex and triangle counts. Returns the process exit code: 0, or 1 after printing the error.
int run_make_samples(const std::string& out_dir);

int command_make_samples_cli(const std::vector<std::string>& argv);  // parses, then run_make_samples

}  // namespace rs
