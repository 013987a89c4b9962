#include "ui/test_hooks.h"

#include <cstdio>
#include <cstdlib>
#include <map>

namespace rs {

bool test_hooks_enabled() {
    static const bool enabled = std::getenv("RIGSTUDIO_TEST_HOOKS") != nullptr;
    return enabled;
}

void test_hook(const std::string& key, const std::string& value) {
    if (!test_hooks_enabled()) return;
    static std::map<std::string, std::string> shown;
    std::string& last = shown[key];
    if (last == value) return;
    last = value;
    std::printf("hook %s %s\n", key.c_str(), value.c_str());
}

}  // namespace rs
