// The files of ../shared/fuzz/ (the issue #16 campaign: they crashed or hung OpenMesh's readers)
// through the real binary, with the command named in the file: exit status 1, one line on
// stderr naming the file, and done well within the hang limit.
#include "support/test_support.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <sys/wait.h>
#include <filesystem>

using namespace rs;

namespace {

// Not a speed limit (`timeout` kills a hang after it): each file is refused in about 0.15 s.
constexpr int kHangLimitSeconds = 10;

test::RunResult run_within(int seconds, const std::string& args) {
    const std::string dir = test::temp_dir();
    const std::string cmd = "timeout " + std::to_string(seconds) + " '" + RIGSTUDIO_BINARY + "' " + args + " >'" + dir +
                            "/out' 2>'" + dir + "/err' </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::read_file(dir + "/out"), test::read_file(dir + "/err")};
}

}  // namespace

TEST(FuzzRegressions, SharedCrashAndHangFilesAreRefusedByTheBinary) {
    const std::string probe = test::shared_asset("Fox.glb");
    if (probe.empty()) GTEST_SKIP() << "../shared is absent (fresh clone): skipped";
    const std::filesystem::path dir = std::filesystem::path(probe).parent_path().parent_path() / "fuzz";
    const std::string out = test::temp_dir();
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string file = entry.path().string(), name = entry.path().filename().string();
        SCOPED_TRACE(name);
        const bool build = name.find("_build.") != std::string::npos;
        const std::string args = (build ? "build '" + file + "' --out '" + out + "/x.glb'" : "widgets '" + file + "' --out '" + out + "/x.json'");
        const auto t0 = std::chrono::steady_clock::now();
        const test::RunResult r = run_within(kHangLimitSeconds, args);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "fuzz regression: " << name << ": exit " << r.exit_code << " in " << s << " s: " << r.err;
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_EQ(r.err.rfind("rigstudio: " + file + ": ", 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out + (build ? "/x.glb" : "/x.json")));
        ++files;
    }
    EXPECT_EQ(files, 7);
}
