#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>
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

void test_hook_item(std::string key) {
    if (!test_hooks_enabled()) return;
    key.erase(std::remove(key.begin(), key.end(), ' '), key.end());  // one word: "field:RotateZ"
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    char at[48];
    std::snprintf(at, sizeof at, "%.1f %.1f", 0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
    test_hook(key, at);
}

}  // namespace rs
