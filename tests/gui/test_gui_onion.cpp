// The onion skin in the window (real X input from xdotool under Xvfb, issue #15): a project whose
// clip moves the left foot out to the side between frames 1 and 21 (made by `rigstudio key`),
// at frame 11 by a click on the ruler. O shows four ghosts (two before, two after): the F12
// screenshot gains red pixels on the side the foot comes from and green ones on the side it
// goes to; O again takes them away. The timeline's checkbox does the same.
#include "core/project/scene.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

struct Tint {
    int red = 0, green = 0;
    float red_x = 0.0f, green_x = 0.0f;  // their mean columns
};

// The tinted pixels of the viewport (the window's middle, clear of the panels and timeline).
Tint tint_of(const test::PngImage& png) {
    Tint t;
    for (int y = 40; y < png.h - 160; ++y)
        for (int x = 300; x < png.w - 320; ++x) {
            const glm::ivec3 c = png.at(x, y);
            if (c.r > c.g + 30 && c.r > c.b + 30) ++t.red, t.red_x += float(x);
            if (c.g > c.r + 30 && c.g > c.b + 30) ++t.green, t.green_x += float(x);
        }
    if (t.red) t.red_x /= float(t.red);
    if (t.green) t.green_x /= float(t.green);
    return t;
}

// F12, and the tint of that screenshot (copied to `copy_to`). Screenshots are numbered: the
// newest "screenshot PATH" line is this one.
Tint screenshot_tint(test::GuiSession& s, const std::string& copy_to) {
    const std::string prefix = "rigstudio: screenshot ";
    const auto shots = [&] {
        std::vector<std::string> v;
        for (const std::string& l : s.app.lines())
            if (l.rfind(prefix, 0) == 0) v.push_back(l.substr(prefix.size()));
        return v;
    };
    const size_t before = shots().size();
    s.press("F12");
    for (int i = 0; i < 1000 && shots().size() == before; ++i)
        if (!s.app.next_line(10.0)) break;
    const std::vector<std::string> now = shots();
    EXPECT_GT(now.size(), before) << "no screenshot";
    if (now.size() == before) return {};
    fs::copy_file(now.back(), copy_to, fs::copy_options::overwrite_existing);
    return tint_of(test::load_png(copy_to));
}

}  // namespace

TEST(GuiOnion, OShowsTintedGhostsOfTheMovingFootAndHidesThem) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb"), project = dir + "/hero.rig.json";
    test::write_file(dir + "/rest.json", R"({"controls": {"L_legIk_ctrl": {"translate": [0, 0, 0]}}})");
    test::write_file(dir + "/out.json", R"({"controls": {"L_legIk_ctrl": {"translate": [0.4, 0, 0]}}})");
    const auto key = test::run_rigstudio("key '" + mesh + "' --clip walk --frame 1 --pose '" + dir + "/rest.json' --frame 21 --pose '" +
                                         dir + "/out.json' --interpolation linear --out '" + project + "'");
    ASSERT_EQ(key.exit_code, 0) << key.err;

    test::GuiSession s(project, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Built the rig").has_value());
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value()) << "the ghosts are GPU-skinned";
    const std::vector<float> ruler = s.hook("timeline");  // first frame x, y, last frame x
    ASSERT_EQ(ruler.size(), 3u);
    s.click({ruler[0] + (ruler[2] - ruler[0]) * 0.5f, ruler[1]});  // frame 11 of 1..21
    ASSERT_NEAR(s.hook("anim")[0], 11.0f, 1e-3f);
    s.move({640.0f, 60.0f});
    s.press("1");  // front view
    s.press("h");  // the posed mesh alone: the side-coloured controls would add their own red and green
    s.app.wait_frames();

    const Tint before = screenshot_tint(s, dir + "/onion_off.png");
    s.press("o");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Onion skin on: 2 ghost(s) before, 2 after").has_value());
    s.app.wait_frames();
    EXPECT_EQ(s.hook("onion"), (std::vector<float>{4.0f, 4.0f})) << "four ghosts, each frame evaluated once";
    const Tint on = screenshot_tint(s, dir + "/onion_on.png");
    s.press("o");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Onion skin off").has_value());
    s.app.wait_frames();
    const Tint after = screenshot_tint(s, dir + "/onion_off_again.png");
    // The checkbox turns it on as the key does.
    ASSERT_TRUE(s.click_hook("checkbox:Onion"));
    s.app.wait_frames();
    EXPECT_EQ(s.hook("onion")[0], 4.0f);
    std::printf("onion: red %d, green %d pixels off; %d, %d on (mean columns %.0f, %.0f); %d, %d off again; see %s\n",
                before.red, before.green, on.red, on.green, on.red_x, on.green_x, after.red, after.green,
                (dir + "/onion_on.png").c_str());
    EXPECT_GT(on.red - before.red, 150) << "no red ghosts (the frames before)";
    EXPECT_GT(on.green - before.green, 150) << "no green ghosts (the frames after)";
    // The foot goes out to the character's left, the screen's right (front view): the ghosts
    // of later frames are farther right than those of earlier ones.
    EXPECT_GT(on.green_x, on.red_x);
    EXPECT_EQ(after.red, before.red);
    EXPECT_EQ(after.green, before.green);
    s.quit();
}
