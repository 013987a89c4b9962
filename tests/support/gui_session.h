// The app under Xvfb driven as a user drives it (xdotool), for GUI tests: keys held across
// frames (ImGui samples key state once a frame), mouse moves and clicks that wait for the app
// to draw, and the positions it reports with RIGSTUDIO_TEST_HOOKS ("hook KEY x y").
#pragma once
#include "support/app_process.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace rs::test {

// The 3D view's height in rig mode in the 1280x800 window: it ends above the status bar (26
// pixels) and the collapsed timeline (100), so points project with this height there.
inline constexpr int kRigViewHeight = 800 - 26 - 100;

class GuiSession {
public:
    // Starts the app on `file` at 1280x800 with its state (autosave) under `dir`.
    GuiSession(const std::string& file, const std::string& dir);
    bool start();  // waits for "rigstudio: ready" and focuses the window

    void press(const std::string& keys);
    void move(glm::vec2 p);
    void click(glm::vec2 p, const std::string& modifier = "");
    void drag(glm::vec2 from, glm::vec2 to, int steps);  // the left button, in `steps` moves
    bool click_hook(const std::string& key, const std::string& modifier = "");  // false if never reported
    std::vector<float> hook(const std::string& key);  // the latest report's numbers
    bool build_rig();                                  // B, then waits for "Built the rig"
    bool pick(const std::string& control);             // its picker button, then waits for "selected CONTROL"
    void quit();  // Ctrl+Q; expects exit status 0

    AppProcess app;
    std::string window;
};

}  // namespace rs::test
