// The curve view and the dope sheet in the window (real X input from xdotool under Xvfb, issue
// #15). Curve view: the left foot's IK control keyed on frames 1 and 24 (lifted there), the
// channel box's translateY field right-clicked > Show curve; the frame-24 dot dragged up 60 px
// changes the key's value by 60 x the view's values per pixel (in the saved project and the pose
// at frame 24), the foot's manipulator rises on screen, Frame all brings the dot (now above the
// plot) back into view, and Ctrl+Z gives the old value back.
// Dope sheet: both IK feet keyed on 1 and 24, Rows expanded (the 3D view shrinks above the
// taller timeline), the left foot's frame-24 tick dragged to frame 12 moves only its keys (the
// saved project), a click on a tick selects that key, Ctrl+Z puts the keys back.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <cmath>
#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

constexpr float kRightPanel = 300.0f, kWindowW = 1280.0f;

// A rigged biped copied to `dir`, the left foot's IK control selected.
void rig_and_pick_foot(test::GuiSession& s) {
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    ASSERT_TRUE(s.build_rig());
    ASSERT_TRUE(s.pick("L_legIk_ctrl"));
}

void save(test::GuiSession& s, const std::string& path) {
    s.move({640.0f, 60.0f});
    s.press("ctrl+s");
    ASSERT_EQ(s.hook("popups"), (std::vector<float>{1.0f})) << "no Save As dialog";
    s.press("Return");  // the Save As dialog's suggested path
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + path).has_value());
}

}  // namespace

TEST(GuiCurve, DragAKeyDotUpByTheViewsScaleMovesTheFootAndUndoRestoresIt) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::GuiSession s(test::sample_copy("biped", dir + "/hero.glb"), dir);
    ASSERT_NO_FATAL_FAILURE(rig_and_pick_foot(s));
    // The 3D view ends above the timeline and the status bar (26 + 100 pixels).
    EXPECT_EQ(s.hook("view"), (std::vector<float>{1280.0f, 800.0f - 126.0f}));

    // Keys on frame 1 (rest) and frame 24 (lifted 60 px with the manipulator's Y arrow).
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed 1 control(s) at frame 1").has_value());
    const std::vector<float> ruler = s.hook("timeline");
    ASSERT_EQ(ruler.size(), 3u);
    s.click({ruler[2], ruler[1]});
    ASSERT_NEAR(s.hook("anim")[0], 24.0f, 1e-3f);
    s.move({640.0f, 60.0f});
    s.press("w");
    const std::vector<float> handles = s.hook("manipulator translate");
    ASSERT_EQ(handles.size(), 8u) << "no translate manipulator";
    s.drag({handles[2], handles[3]}, {handles[2], handles[3] - 60.0f}, 6);
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed 1 control(s) at frame 24").has_value());
    const float keyed = s.hook("anim")[2];
    ASSERT_GT(keyed, 0.01f) << "the manipulator did not lift the foot";
    const float centre_before = s.hook("manipulator translate")[7];

    // Right click on the channel box's Translate Y > Show curve.
    const std::vector<float> field = s.hook("field:TranslateY");
    ASSERT_EQ(field.size(), 2u);
    s.move({field[0], field[1]});
    test::xdotool("mousedown 3");
    s.app.wait_frames();
    test::xdotool("mouseup 3");
    s.app.wait_frames();
    ASSERT_TRUE(s.click_hook("menu:ShowCurve"));
    const std::vector<float> dots = s.hook("curve-keys"), scale = s.hook("curve-scale");
    ASSERT_EQ(dots.size(), 4u) << "the curve view shows no two keys";
    ASSERT_EQ(scale.size(), 2u);
    const float per_px = scale[0];
    EXPECT_GT(dots[1], dots[3]) << "the frame-24 key is above the frame-1 key";
    // The dots are the keys' values at the view's scale.
    EXPECT_NEAR(keyed / per_px, dots[1] - dots[3], 1.0f);

    // The frame-24 dot up by 60 pixels: the value rises by 60 x the scale, the frame stays.
    const glm::vec2 dot(std::round(dots[2]), std::round(dots[3]));
    s.drag(dot, dot - glm::vec2(0.0f, 60.0f), 6);
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Key L_legIk_ctrl.translateY at frame 24").has_value());
    const float expected = keyed + 60.0f * per_px;
    EXPECT_NEAR(s.hook("anim")[2], expected, 2e-5f);  // the pose at frame 24, live
    const std::vector<float> moved = s.hook("curve-keys");
    ASSERT_EQ(moved.size(), 4u);
    EXPECT_NEAR(moved[2], dots[2], 0.01f);  // the same frame
    // The foot (its manipulator's centre) rose on screen.
    EXPECT_LT(s.hook("manipulator translate")[7], centre_before - 3.0f);

    ASSERT_NO_FATAL_FAILURE(save(s, dir + "/hero.rig.json"));
    const Project saved = load_project(dir + "/hero.rig.json");
    const AnimCurve& ty = saved.clips.at(0).controls.at("L_legIk_ctrl").channels[1];
    ASSERT_EQ(ty.keys.size(), 2u);
    EXPECT_EQ(ty.keys[1].frame, 24.0f);
    EXPECT_NEAR(ty.keys[1].value, expected, 2e-5f);

    // Frame all: the raised key (above the plot now) comes back to the top of the view, where
    // it was before the drag, the scale grown by the value's ratio. The screenshot has its dot
    // where the hook says, white (the picked key).
    ASSERT_TRUE(s.click_hook("button:FrameAll"));
    const std::vector<float> framed = s.hook("curve-keys");
    ASSERT_EQ(framed.size(), 4u);
    EXPECT_NEAR(framed[3], dots[3], 0.01f);
    EXPECT_NEAR(s.hook("curve-scale")[0], per_px * expected / keyed, 1e-3f * per_px);
    // F over the curve view frames the curve (already framed: it stays) and leaves the 3D
    // view's camera alone: the foot's manipulator stays where it is on screen.
    const std::vector<float> before_f = s.hook("manipulator translate");
    s.move({framed[2] - 40.0f, framed[3] + 30.0f});
    s.press("f");
    s.app.wait_frames();
    const std::vector<float> after_f = s.hook("manipulator translate");
    ASSERT_EQ(after_f.size(), 8u);
    EXPECT_NEAR(after_f[6], before_f[6], 0.5f);
    EXPECT_NEAR(after_f[7], before_f[7], 0.5f);
    EXPECT_NEAR(s.hook("curve-keys")[3], framed[3], 0.01f);
    s.move({kWindowW - 60.0f, 60.0f});
    s.press("F12");
    const auto shot = s.app.seen_or_wait("rigstudio: screenshot ");
    ASSERT_TRUE(shot.has_value());
    const test::PngImage png = test::load_png(shot->substr(std::string("rigstudio: screenshot ").size()));
    int dot_pixels = 0;
    for (int dx = -3; dx <= 3; ++dx)
        for (int dy = -3; dy <= 3; ++dy) {
            const glm::ivec3 c = png.at(int(std::lround(framed[2])) + dx, int(std::lround(framed[3])) + dy);
            dot_pixels += (c.r > 235 && c.g > 235 && c.b > 235);  // the picked key's dot is white
        }
    EXPECT_GT(dot_pixels, 15) << "no key dot at the dragged key";

    // Ctrl+Z: the key's old value, the foot back.
    s.move({640.0f, 60.0f});
    s.press("ctrl+z");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Undo (keys)").has_value());
    EXPECT_EQ(s.hook("anim")[2], keyed);
    ASSERT_TRUE(s.click_hook("button:FrameAll"));  // framed as at first: the dot where it was
    EXPECT_NEAR(s.hook("curve-keys")[3], dots[3], 0.01f);
    EXPECT_NEAR(s.hook("manipulator translate")[7], centre_before, 0.05f);
    s.quit();
}

TEST(GuiCurve, DopeSheetRowsMoveOneControlsKeysAndTheViewEndsAboveThem) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::GuiSession s(test::sample_copy("biped", dir + "/hero.glb"), dir);
    ASSERT_NO_FATAL_FAILURE(rig_and_pick_foot(s));
    const std::vector<float> other = s.hook("picker:R_legIk_ctrl");
    ASSERT_EQ(other.size(), 2u);
    s.click({other[0], other[1]}, "shift");
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed 2 control(s) at frame 1").has_value());
    std::vector<float> ruler = s.hook("timeline");
    s.click({ruler[2], ruler[1]});
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed 2 control(s) at frame 24").has_value());

    // The onion skin's step field fits the 1280-pixel window (left of the channel box).
    ASSERT_TRUE(s.click_hook("checkbox:Onion"));
    const std::vector<float> step = s.hook("field:OnionStep");
    ASSERT_EQ(step.size(), 2u);
    EXPECT_LT(step[0] + 11.0f, kWindowW - kRightPanel - 8.0f);
    ASSERT_TRUE(s.click_hook("checkbox:Onion"));

    // Rows: one per selected control; the timeline grows by 4 + 2 x 18 pixels, the 3D view shrinks.
    ASSERT_TRUE(s.click_hook("button:Rows"));
    EXPECT_EQ(s.hook("view"), (std::vector<float>{1280.0f, 800.0f - 126.0f - 40.0f}));
    const std::vector<float> left = s.hook("dope-row:L_legIk_ctrl"), right = s.hook("dope-row:R_legIk_ctrl");
    ASSERT_EQ(left.size(), 1u);
    ASSERT_EQ(right.size(), 1u);
    EXPECT_NEAR(std::abs(right[0] - left[0]), 18.0f, 0.01f);  // neighbouring rows
    ruler = s.hook("timeline");
    ASSERT_EQ(ruler.size(), 3u);
    const auto x_of = [&](float f) { return ruler[0] + (f - 1.0f) * (ruler[2] - ruler[0]) / 23.0f; };

    // The left foot's frame-24 tick to frame 12.
    s.drag({std::round(x_of(24.0f)), left[0]}, {std::round(x_of(12.0f)), left[0]}, 8);
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Moved ").has_value());
    EXPECT_EQ(s.hook("keys"), (std::vector<float>{1.0f, 12.0f, 24.0f}));
    EXPECT_EQ(s.hook("dope-key"), (std::vector<float>{12.0f}));
    EXPECT_NEAR(s.hook("anim")[0], 12.0f, 1e-3f);
    // A click on the right foot's frame-1 tick selects that key and goes to frame 1.
    s.click({std::round(x_of(1.0f)), right[0]});
    EXPECT_TRUE(s.app.seen_or_wait("hook dope-key R_legIk_ctrl 1").has_value());
    EXPECT_NEAR(s.hook("anim")[0], 1.0f, 1e-3f);

    ASSERT_NO_FATAL_FAILURE(save(s, dir + "/hero.rig.json"));
    const Project saved = load_project(dir + "/hero.rig.json");
    EXPECT_EQ(keyed_frames(saved.clips.at(0), {"L_legIk_ctrl"}), (std::vector<float>{1.0f, 12.0f}));
    EXPECT_EQ(keyed_frames(saved.clips.at(0), {"R_legIk_ctrl"}), (std::vector<float>{1.0f, 24.0f}));
    s.move({640.0f, 60.0f});
    s.press("F12");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: screenshot ").has_value());

    s.move({640.0f, 60.0f});
    s.press("ctrl+z");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Undo (keys)").has_value());
    EXPECT_EQ(s.hook("keys"), (std::vector<float>{1.0f, 24.0f}));
    s.quit();
}
