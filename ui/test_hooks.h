// What GUI tests read from the app's standard output when RIGSTUDIO_TEST_HOOKS is set: where
// things are on screen ("hook KEY VALUE"), printed only when the value changes, so a test
// can find a picker button or a manipulator handle without guessing pixels.
#pragma once
#include <string>

namespace rs {

bool test_hooks_enabled();
void test_hook(const std::string& key, const std::string& value);
// The centre of the last ImGui item, as "hook KEY x y" (spaces are taken out of the key).
void test_hook_item(std::string key);

}  // namespace rs
