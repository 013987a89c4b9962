// Animating in the window (real X input from xdotool under Xvfb, issue #15): pick the left
// foot's IK control, S keys it on frame 1; a click on the timeline's ruler goes to frame 24,
// the translate manipulator lifts the foot and S keys it there. Play (looping): every frame
// drawn has the foot on the smooth curve between the keys, which passes the midpoint of the
// rise at frame 12.5, with frames drawn on both sides of it. Ctrl+Z takes the frame-24 key away; the saved project keeps the
// frame-1 key only. An F12 screenshot shows the key ticks on the ruler. Right click Key (S) >
// Key every control keys the whole rig on frame 1.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

using namespace rs;
namespace fs = std::filesystem;

namespace {

struct Sample {
    float frame, ty;
};

// "hook anim FRAME TX TY TZ" lines as the app prints them.
std::optional<Sample> anim_line(const std::string& line) {
    if (line.rfind("hook anim ", 0) != 0) return std::nullopt;
    std::istringstream in(line.substr(10));
    float f, tx, ty, tz;
    if (!(in >> f >> tx >> ty >> tz)) return std::nullopt;
    return Sample{f, ty};
}

}  // namespace

TEST(GuiAnim, KeyTheFootPlayThroughTheMidpointAndUndoTheKey) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    ASSERT_TRUE(s.build_rig());
    ASSERT_TRUE(s.pick("L_legIk_ctrl"));

    // S on frame 1.
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed 1 control(s) at frame 1").has_value());
    EXPECT_EQ(s.hook("keys"), (std::vector<float>{1.0f}));

    // A click on the ruler's last frame: frame 24 (the new clip's range is 1..24).
    const std::vector<float> ruler = s.hook("timeline");
    ASSERT_EQ(ruler.size(), 3u);
    s.click({ruler[2], ruler[1]});
    ASSERT_NEAR(s.hook("anim")[0], 24.0f, 1e-3f);

    // Lift the foot 90 px with the translate manipulator's Y arrow, then S.
    s.move({640.0f, 60.0f});
    s.press("w");
    const std::vector<float> handles = s.hook("manipulator translate");
    ASSERT_EQ(handles.size(), 8u) << "no translate manipulator";
    s.drag({handles[2], handles[3]}, {handles[2], handles[3] - 90.0f}, 9);
    const float top = s.hook("anim")[2];
    ASSERT_GT(top, 0.02f) << "the drag did not lift the foot";
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed 1 control(s) at frame 24").has_value());
    EXPECT_EQ(s.hook("keys"), (std::vector<float>{1.0f, 24.0f}));

    // Back to frame 1 (the ruler's first frame) and play; follow the frame and the foot's height.
    s.click({ruler[0], ruler[1]});
    ASSERT_NEAR(s.hook("anim")[0], 1.0f, 1e-3f);
    EXPECT_NEAR(s.hook("anim")[2], 0.0f, 1e-6f);
    ASSERT_TRUE(s.click_hook("button:Play"));
    // Looping: samples from several passes (a loaded machine draws a few frames a second).
    std::vector<Sample> played;
    for (int i = 0; i < 20000 && played.size() < 16; ++i) {
        const auto line = s.app.next_line(10.0);
        ASSERT_TRUE(line.has_value()) << "the app stopped printing while playing";
        if (const auto sample = anim_line(*line)) played.push_back(*sample);
    }
    ASSERT_TRUE(s.click_hook("button:Play"));  // pause
    ASSERT_GE(played.size(), 16u) << "too few frames drawn while playing";
    // Two smooth keys, flat at both ends: the height at frame f is top * (3u^2 - 2u^3) with
    // u = (f - 1) / 23, so the foot passes half its rise at frame 12.5. Every drawn frame is on
    // that curve, and frames were drawn on both sides of the midpoint.
    int below = 0, above = 0;
    for (const Sample& p : played) {
        const float u = std::clamp((p.frame - 1.0f) / 23.0f, 0.0f, 1.0f);
        EXPECT_NEAR(p.ty, top * (3 * u * u - 2 * u * u * u), 0.01f * top) << "frame " << p.frame;
        EXPECT_GE(p.frame, 1.0f);
        EXPECT_LT(p.frame, 25.0f);
        below += p.frame < 12.0f && p.ty < 0.5f * top;
        above += p.frame > 13.0f && p.ty > 0.5f * top;
    }
    EXPECT_GT(below, 0);
    EXPECT_GT(above, 0);

    // The screenshot: yellow key ticks on the ruler at frames 1 and 24.
    s.press("F12");
    const auto shot = s.app.seen_or_wait("rigstudio: screenshot ");
    ASSERT_TRUE(shot.has_value());
    const test::PngImage png = test::load_png(shot->substr(std::string("rigstudio: screenshot ").size()));
    ASSERT_GT(png.w, 0);
    int yellow = 0;
    for (int x : {int(ruler[0]), int(ruler[2])})
        for (int dx = -2; dx <= 2; ++dx)
            for (int dy = -6; dy <= 6; ++dy) {
                const glm::ivec3 c = png.at(x + dx, int(ruler[1]) + 4 + dy);
                yellow += c.r > 200 && c.g > 160 && c.b < 90;
            }
    EXPECT_GT(yellow, 40) << "no key ticks on the ruler";

    // Undo takes the frame-24 key away.
    s.move({640.0f, 60.0f});
    s.press("ctrl+z");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Undo (keys)").has_value());
    EXPECT_EQ(s.hook("keys"), (std::vector<float>{1.0f}));

    // Right click Key (S) > Key every control, on frame 1: the whole rig keyed there.
    s.click({ruler[0], ruler[1]});
    const std::vector<float> key_button = s.hook("button:SetKey");
    ASSERT_EQ(key_button.size(), 2u);
    s.move({key_button[0], key_button[1]});
    test::xdotool("mousedown 3");
    s.app.wait_frames();
    test::xdotool("mouseup 3");
    s.app.wait_frames();
    ASSERT_TRUE(s.click_hook("menu:KeyAll"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Keyed every control at frame 1").has_value());
    s.move({640.0f, 60.0f});
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + dir + "/hero.rig.json").has_value());
    s.quit();
    const Project project = load_project(dir + "/hero.rig.json");
    ASSERT_EQ(project.clips.size(), 1u);
    const ControlAnim& foot = project.clips[0].controls.at("L_legIk_ctrl");
    ASSERT_EQ(foot.channels[1].keys.size(), 1u);
    EXPECT_EQ(foot.channels[1].keys[0].frame, 1.0f);
    // Every control of the rig has its keys, all on frame 1.
    Scene scene = open_scene(dir + "/hero.rig.json");
    const Rig rig = build_scene_rig(scene).result.rig;
    EXPECT_EQ(project.clips[0].controls.size(), rig.controls.size());
    EXPECT_EQ(keyed_frames(project.clips[0]), (std::vector<float>{1.0f}));
}
