// Runs three.js on an exported file (tests/support/skin_with_three.mjs: node and the npm package
// three that scripts/setup.sh installs into tools/three) and returns the skinned vertex
// positions it computes. A missing node or three is a failure, not a skip: the set-up command
// installs both.
#pragma once
#include "support/test_support.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace rs::test {

struct ThreeResult {
    bool ran = false;
    std::string problem;               // why it did not run
    std::vector<glm::vec3> positions;  // in the file's vertex order
};

// `clip`: apply that animation at its first key ("" for the pose on the nodes).
inline ThreeResult skin_with_three(const std::string& file, const std::string& clip = "") {
    ThreeResult r;
    const std::string dir = temp_dir();
    const std::string script = bundled_asset("../tests/support/skin_with_three.mjs");
    std::string cmd = "node '" + script + "' '" + file + "'";
    if (!clip.empty()) cmd += " --clip '" + clip + "'";
    cmd += " >'" + dir + "/out' 2>'" + dir + "/err' </dev/null";
    const int status = std::system(cmd.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0) {
        r.problem = code == 127 ? "node is not installed (scripts/setup.sh installs it)"
                                : "skin_with_three.mjs exited with " + std::to_string(code) + ": " + read_file(dir + "/err");
        return r;
    }
    const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/out"), nullptr, false);
    if (!j.is_object() || !j.contains("positions") || !j["positions"].is_array()) {
        r.problem = "skin_with_three.mjs printed no positions";
        return r;
    }
    const auto& p = j["positions"];
    for (size_t i = 0; i + 2 < p.size(); i += 3) r.positions.emplace_back(p[i].get<float>(), p[i + 1].get<float>(), p[i + 2].get<float>());
    r.ran = r.positions.size() == j.value("vertices", size_t(0));
    if (!r.ran) r.problem = "skin_with_three.mjs gave " + std::to_string(r.positions.size()) + " positions for " +
                            std::to_string(j.value("vertices", size_t(0))) + " vertices";
    return r;
}

}  // namespace rs::test
