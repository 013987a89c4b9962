// A user fixing how a file's up axis was read: start the app on spot laid face down as a +Z-up
// OBJ has it (RigStudio stands it up from its legs), press 3 for the side view, click the Fit
// panel's Up "+Y" (xdotool), then "+Z", saving after each. The side-view screenshots show the
// skin standing on its feet, then on its nose (read +Y up), then standing again as opened; each
// saved project holds the axes and the widgets fitted as reading the file so fits them.
#include "core/fit/upright.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

using namespace rs;
namespace fs = std::filesystem;

namespace {

// How much of the grey skin's width in the 3D view stands on its lowest rows (the bottom 4% of
// its height): a standing character's feet, a character on its nose next to nothing.
float share_on_the_ground(const test::PngImage& img) {
    int left = img.w, right = -1, top = img.h, bottom = -1;
    for (const glm::ivec2& p : test::skin_pixels(img, int(kPanelWidth) + 4))
        left = std::min(left, p.x), right = std::max(right, p.x), top = std::min(top, p.y), bottom = std::max(bottom, p.y);
    if (right <= left) return 0.0f;
    int on_ground = 0;
    for (int x = left; x <= right; ++x) {
        bool any = false;
        for (int y = bottom - (bottom - top) / 25; y <= bottom; ++y) any = any || test::skin_grey(img.at(x, y));
        on_ground += any;
    }
    return float(on_ground) / float(right - left + 1);
}

// The share of the 3D view's pixels that differ between two screenshots.
float changed(const test::PngImage& a, const test::PngImage& b) {
    int differ = 0, all = 0;
    for (int y = 30; y < a.h - 30; ++y)
        for (int x = int(kPanelWidth) + 4; x < a.w; ++x, ++all) {
            const glm::ivec3 d = glm::abs(a.at(x, y) - b.at(x, y));
            differ += std::max({d.r, d.g, d.b}) > 24;
        }
    return float(differ) / float(all);
}

}  // namespace

TEST(GuiUp, UpPlusYLaysAZUpCharacterDownAndPlusZStandsItAgain) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    RS_REQUIRE_SHARED_ASSET(spot, "spot.obj");
    const std::string dir = test::temp_dir();
    const std::string mesh = dir + "/spot.obj";
    fs::copy_file(test::moved_obj(spot, [](glm::vec3 p) { return glm::vec3(p.x, -p.z, p.y); }, "z_up"), mesh);
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    s.press("3");
    // The n-th F12 screenshot, with the pointer off the panel (no tooltip in it).
    const auto screenshot = [&](int n) {
        s.move({1200.0f, 740.0f});
        s.press("F12");
        return s.app.nth_line("rigstudio: screenshot ", n).has_value();
    };
    ASSERT_TRUE(screenshot(1));

    ASSERT_TRUE(s.click_hook("radio:UpY"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Read +Y up, front +Z by hand").has_value());
    ASSERT_TRUE(screenshot(2));
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 1).has_value());
    const std::string project = dir + "/spot.rig.json";
    fs::copy_file(project, dir + "/y_up.rig.json");

    ASSERT_TRUE(s.click_hook("radio:UpZ"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Read +Z up, front -Y by hand").has_value());
    ASSERT_TRUE(screenshot(3));
    s.press("ctrl+s");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 2).has_value());
    s.quit();

    const std::string prefix = "rigstudio: screenshot ";
    std::vector<test::PngImage> shots;
    for (int i = 0; i < 3; ++i) shots.push_back(test::load_png(s.app.nth_line(prefix, i + 1)->substr(prefix.size())));
    const float ground[3] = {share_on_the_ground(shots[0]), share_on_the_ground(shots[1]), share_on_the_ground(shots[2])};
    std::printf("the skin's width on the ground: standing %.2f, read +Y up %.2f, +Z up again %.2f; the view changed %.3f, then %.3f from the first\n",
                ground[0], ground[1], ground[2], changed(shots[0], shots[1]), changed(shots[0], shots[2]));
    EXPECT_GT(ground[0], 0.15f);  // its feet: two legs of four seen side on, their soles rounded
    EXPECT_LT(ground[1], 0.5f * ground[0]);
    EXPECT_GT(changed(shots[0], shots[1]), 0.05f);
    EXPECT_LT(changed(shots[0], shots[2]), 0.002f);  // standing again as opened
    const Project lying = load_project(dir + "/y_up.rig.json");
    EXPECT_EQ(lying.axes.up, "+Y");
    EXPECT_LT(test::worst_widget_gap(lying, reread_scene(open_scene(mesh), Axes{}).project), 1e-5f);
    const Project standing = load_project(project);
    EXPECT_EQ(standing.axes.up, "+Z");
    EXPECT_EQ(standing.turn, 2);
    EXPECT_LT(test::worst_widget_gap(standing, open_scene(mesh).project), 1e-5f);
}
