// The app restarts itself once with huge pages and one OpenMP thread (core/base/process_tuning.h):
// the running window's environment holds both, and it is the same process the test started.
#include "core/project/scene.h"
#include "support/app_process.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

using namespace rs;

namespace {

std::vector<std::string> environment_of(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::string> out;
    std::stringstream ss(all);
    for (std::string entry; std::getline(ss, entry, '\0');) out.push_back(entry);
    return out;
}

bool has(const std::vector<std::string>& env, const std::string& entry) {
    return std::find(env.begin(), env.end(), entry) != env.end();
}

std::string value_of(const std::vector<std::string>& env, const std::string& name) {
    for (const std::string& e : env)
        if (e.rfind(name + "=", 0) == 0) return e.substr(name.size() + 1);
    return "";
}

}  // namespace

TEST(GuiProcessTuning, TheAppRunsWithHugePagesAndOneOpenMpThread) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::AppProcess app({bundled_sample("quadruped"), "--size", "800x600"},
                         {"RIGSTUDIO_TEST_HOOKS=1", "XDG_STATE_HOME=" + dir + "/state", "RIGSTUDIO_TUNED=", "OMP_THREAD_LIMIT="});
    ASSERT_TRUE(app.wait_for("rigstudio: ready").has_value());
    const std::vector<std::string> env = environment_of(app.pid());
    ASSERT_FALSE(env.empty()) << "no /proc environment for the app";
    EXPECT_TRUE(has(env, "RIGSTUDIO_TUNED=1"));
    EXPECT_TRUE(has(env, "OMP_THREAD_LIMIT=1"));
    std::string thp;
    std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), thp);
    const bool asked = value_of(env, "GLIBC_TUNABLES").find("glibc.malloc.hugetlb=1") != std::string::npos;
    EXPECT_EQ(asked, thp.find("[madvise]") != std::string::npos) << "THP mode: " << thp;
}
