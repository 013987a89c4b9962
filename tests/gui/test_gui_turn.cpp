// A user fixing a character's facing: start the app on spot (whose shape turns it 180 degrees
// to face +Z), press 3 for the side view, click the Fit panel's Turn "Around" (xdotool), then
// "Left", saving after each. The side-view screenshots (turning keeps the view) have the head
// (the highest point of the grey skin) on the left before and on the right after; each saved
// project holds the turn and the widgets fitted as opening the file that way fits them.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <filesystem>
#include <optional>

using namespace rs;
namespace fs = std::filesystem;

namespace {

// Where the head is across the view, from -1 (left edge of the skin) to 1 (right edge): the
// x of the highest grey skin pixel in the 3D view.
float head_across(const std::string& png_path) {
    const std::vector<glm::ivec2> skin = test::skin_pixels(test::load_png(png_path), int(kPanelWidth) + 4);
    if (skin.empty()) return 0.0f;
    const int top_x = skin.front().x;  // the first row with skin is the highest
    int lo = top_x, hi = top_x;
    for (const glm::ivec2& p : skin) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    if (hi <= lo) return 0.0f;
    return 2.0f * float(top_x - lo) / float(hi - lo) - 1.0f;
}

}  // namespace

TEST(GuiTurn, TurnAroundAndTurnLeftRefitTheCharacterAndTheProjectKeepsTheTurn) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    RS_REQUIRE_SHARED_ASSET(spot, "spot.obj");
    const std::string dir = test::temp_dir();
    const std::string mesh = dir + "/spot.obj";
    fs::copy_file(spot, mesh);
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    s.press("3");
    s.press("F12");
    const auto before = s.app.nth_line("rigstudio: screenshot ", 1);
    ASSERT_TRUE(before.has_value());

    ASSERT_TRUE(s.click_hook("button:TurnAround"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Turned 180 degrees about up by hand").has_value());
    s.press("F12");
    const auto after = s.app.nth_line("rigstudio: screenshot ", 2);
    ASSERT_TRUE(after.has_value());
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 1).has_value());
    const std::string project = dir + "/spot.rig.json";
    fs::copy_file(project, dir + "/around.rig.json");

    ASSERT_TRUE(s.click_hook("button:TurnLeft"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Turned 90 degrees about up by hand").has_value());
    s.press("ctrl+s");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 2).has_value());
    s.quit();

    // The side view looks at the character's left: facing +Z its head is on the left.
    const std::string prefix = "rigstudio: screenshot ";
    const float head_before = head_across(before->substr(prefix.size())), head_after = head_across(after->substr(prefix.size()));
    EXPECT_LT(head_before, -0.3f);
    EXPECT_GT(head_after, 0.3f);

    OpenOptions file_axes;
    file_axes.axes = Axes{};
    const Scene as_file = open_scene(mesh, file_axes);
    const Project around = load_project(dir + "/around.rig.json");
    EXPECT_EQ(around.turn, 0);  // as the file has it: facing -Z
    EXPECT_LT(test::worst_widget_gap(around, as_file.project), 1e-5f);
    const Project left = load_project(project);
    EXPECT_EQ(left.turn, 1);
    EXPECT_LT(test::worst_widget_gap(left, turn_scene(as_file, 1).project), 1e-5f);
}
