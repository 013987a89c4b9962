// Runs the Khronos glTF-Validator (tests/support/validate_gltf.mjs, node and the npm package
// gltf-validator that scripts/setup.sh installs into tools/gltf) on a file. A missing node or
// validator is a failure, not a skip: the set-up command installs both.
#pragma once
#include "support/test_support.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string>
#include <sys/wait.h>

namespace rs::test {

struct ValidatorResult {
    bool ran = false;      // the validator ran and reported
    std::string problem;   // why it did not
    int errors = 0, warnings = 0, infos = 0;
    std::string messages;  // the errors and warnings, for the failure message
};

inline ValidatorResult validate_gltf(const std::string& file) {
    ValidatorResult r;
    const std::string dir = temp_dir();
    const std::string script = bundled_asset("../tests/support/validate_gltf.mjs");
    const std::string cmd = "node '" + script + "' '" + file + "' >'" + dir + "/out' 2>'" + dir + "/err' </dev/null";
    const int status = std::system(cmd.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 127) {
        r.problem = "node is not installed (scripts/setup.sh installs it)";
        return r;
    }
    if (code != 0) {
        r.problem = "validate_gltf.mjs exited with " + std::to_string(code) + ": " + read_file(dir + "/err");
        return r;
    }
    const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/out"), nullptr, false);
    if (!j.is_object()) {
        r.problem = "validate_gltf.mjs printed no JSON: " + read_file(dir + "/out");
        return r;
    }
    r.ran = true;
    r.errors = j.value("errors", -1);
    r.warnings = j.value("warnings", -1);
    r.infos = j.value("infos", -1);
    r.messages = j.value("messages", nlohmann::json::array()).dump(1);
    return r;
}

// Asserts a clean report: 0 errors and 0 warnings (infos and hints are fine).
#define RS_EXPECT_VALID_GLTF(file)                                                                  \
    do {                                                                                            \
        const ::rs::test::ValidatorResult v_ = ::rs::test::validate_gltf(file);                     \
        ASSERT_TRUE(v_.ran) << v_.problem;                                                          \
        EXPECT_EQ(v_.errors, 0) << (file) << ": " << v_.messages;                                   \
        EXPECT_EQ(v_.warnings, 0) << (file) << ": " << v_.messages;                                 \
    } while (0)

}  // namespace rs::test
