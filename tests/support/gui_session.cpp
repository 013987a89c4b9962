#include "support/gui_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace rs::test {

GuiSession::GuiSession(const std::string& file, const std::string& dir)
    : app({file, "--size", "1280x800"}, {"RIGSTUDIO_TEST_HOOKS=1", "XDG_STATE_HOME=" + dir + "/state"}) {}

bool GuiSession::start() {
    if (!app.wait_for("rigstudio: ready")) return false;
    window = xdotool("search --sync --limit 1 --name 'RigStudio'");
    xdotool("windowfocus --sync " + window);  // keys go to the focused window (XTEST)
    return !window.empty();
}

void GuiSession::press(const std::string& keys) {
    xdotool("keydown " + keys);
    app.wait_frames();
    xdotool("keyup " + keys);
    app.wait_frames();
}

void GuiSession::move(glm::vec2 p) {
    xdotool("mousemove --window " + window + " " + std::to_string(int(std::lround(p.x))) + " " + std::to_string(int(std::lround(p.y))));
    app.wait_frames();
}

void GuiSession::click(glm::vec2 p, const std::string& modifier) {
    move(p);
    if (!modifier.empty()) xdotool("keydown " + modifier);
    app.wait_frames();
    xdotool("mousedown 1");
    app.wait_frames();
    xdotool("mouseup 1");
    app.wait_frames();
    if (!modifier.empty()) xdotool("keyup " + modifier);
    app.wait_frames();
}

void GuiSession::drag(glm::vec2 from, glm::vec2 to, int steps) {
    move(from);
    xdotool("mousedown 1");
    app.wait_frames();
    for (int i = 1; i <= steps; ++i) move(from + (to - from) * (float(i) / float(steps)));
    xdotool("mouseup 1");
    app.wait_frames();
}

std::vector<float> GuiSession::hook(const std::string& key) {
    app.wait_frames();
    const std::string prefix = "hook " + key + " ";
    for (auto it = app.lines().rbegin(); it != app.lines().rend(); ++it) {
        if (it->rfind(prefix, 0) != 0) continue;
        std::istringstream in(it->substr(prefix.size()));
        std::vector<float> v;
        std::string word;
        while (in >> word)
            if (std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-') v.push_back(std::stof(word));
        return v;
    }
    return {};
}

bool GuiSession::click_hook(const std::string& key, const std::string& modifier) {
    const std::vector<float> at = hook(key);
    if (at.size() != 2) return false;
    click({at[0], at[1]}, modifier);
    return true;
}

bool GuiSession::build_rig() {
    press("b");
    return app.seen_or_wait("rigstudio: Built the rig").has_value();
}

bool GuiSession::pick(const std::string& control) {
    return click_hook("picker:" + control) && app.seen_or_wait("rigstudio: selected " + control).has_value();
}

void GuiSession::quit() {
    // With unsaved changes the app asks first (it may take a while to answer after a long
    // command); Ctrl+Q again quits without saving.
    xdotool("keydown ctrl+q");
    app.wait_frames(1, 3.0);  // none when it quit at once
    xdotool("keyup ctrl+q");
    for (int i = 0; i < 150 && app.running(); ++i) {
        if (app.seen_or_wait("rigstudio: Unsaved changes", 0.1)) {
            xdotool("keydown ctrl+q");  // the app quits while the keys are down
            EXPECT_EQ(app.wait_exit(), 0);
            xdotool("keyup ctrl+q");
            return;
        }
        const int status = app.wait_exit(0.1);
        if (!app.running()) {
            EXPECT_EQ(status, 0);
            return;
        }
    }
    ADD_FAILURE() << "the app neither quit nor asked about unsaved changes";
}

}  // namespace rs::test
