// View > Materials with the mouse: the bundled dog's brown material (base colour 0.62, 0.42,
// 0.26 linear) shows in the viewport, and turning Materials off in the View menu draws the
// same body in the flat blue-grey. Measured on F12 screenshots: the pixels that change between
// the two are the body's, warm (red above blue) before and cool after.
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <optional>

using namespace rs;

namespace {

std::optional<std::string> nth_screenshot(test::AppProcess& app, size_t n) {
    const std::string prefix = "rigstudio: screenshot ";
    for (;;) {
        size_t seen = 0;
        for (const std::string& line : app.lines())
            if (line.rfind(prefix, 0) == 0 && ++seen == n) return line.substr(prefix.size());
        if (!app.next_line()) return std::nullopt;
    }
}

}  // namespace

TEST(GuiMaterials, ViewMenuTogglesTheMaterialColours) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::GuiSession s(bundled_sample("quadruped"), dir);
    ASSERT_TRUE(s.start());
    s.press("F12");
    const auto on = nth_screenshot(s.app, 1);
    ASSERT_TRUE(on.has_value());
    ASSERT_TRUE(s.click_hook("menu:View"));
    ASSERT_TRUE(s.click_hook("menu:Materials")) << "no Materials item in the View menu";
    s.move({700.0f, 780.0f});  // off the menu bar, so the two pictures differ only in the mesh
    s.press("F12");
    const auto off = nth_screenshot(s.app, 2);
    ASSERT_TRUE(off.has_value());
    ASSERT_TRUE(s.click_hook("menu:View"));
    ASSERT_TRUE(s.click_hook("menu:Materials"));  // and back on
    s.move({700.0f, 780.0f});
    s.press("F12");
    const auto again = nth_screenshot(s.app, 3);
    ASSERT_TRUE(again.has_value());
    s.quit();

    const test::PngImage a = test::load_png(*on), b = test::load_png(*off), c = test::load_png(*again);
    ASSERT_EQ(a.w, 1280);
    ASSERT_EQ(b.w, 1280);
    ASSERT_EQ(c.w, 1280);
    int changed = 0, same_after = 0;
    double warm_on = 0.0, warm_off = 0.0;  // mean red minus blue of the changed pixels
    for (int y = 30; y < a.h - 30; ++y)
        for (int x = int(kPanelWidth) + 4; x < a.w; ++x) {
            const glm::ivec3 p = a.at(x, y), q = b.at(x, y);
            if (std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) < 12) continue;
            ++changed;
            warm_on += p.r - p.b;
            warm_off += q.r - q.b;
            same_after += c.at(x, y) == p;
        }
    ASSERT_GT(changed, 0);
    warm_on /= changed, warm_off /= changed;
    std::printf("Materials: %d body pixels changed, red minus blue %.1f on, %.1f off; %d back as they were\n", changed,
                warm_on, warm_off, same_after);
    EXPECT_GT(changed, 20000);  // the dog covers a good part of the 1280x800 window
    EXPECT_GT(warm_on, 10.0);   // brown under x-ray
    EXPECT_LT(warm_off, 0.0);   // the flat blue-grey
    EXPECT_GE(same_after, changed * 99 / 100);  // Materials on again: the first picture
}

// A texture that cannot be decoded (CesiumMan with its JPEG's start marker overwritten): the app
// opens the file and names the problem once in the log (and the status bar), however many
// frames it draws. (GL test RenderMaterials.BadTexturesFallBack... measures the fallback colour.)
TEST(GuiMaterials, AnUndecodableTextureIsNamedOnce) {
    RS_REQUIRE_SHARED_ASSET(source, "CesiumMan.glb");
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    std::string bytes = test::read_file(source);
    const size_t jpeg = bytes.find("\xff\xd8\xff");  // start of image, then the first marker
    ASSERT_NE(jpeg, std::string::npos) << "CesiumMan.glb carries no JPEG";
    bytes.replace(jpeg, 3, "bad");
    const std::string broken = dir + "/broken_man.glb";
    test::write_file(broken, bytes);
    test::GuiSession s(broken, dir);
    ASSERT_TRUE(s.start());
    ASSERT_TRUE(s.app.wait_frames(20));
    s.quit();
    int named = 0;
    for (const std::string& line : s.app.lines())
        named += line.rfind("rigstudio: ", 0) == 0 && line.find("broken_man.glb: texture 0") != std::string::npos &&
                 line.find("cannot be decoded") != std::string::npos;
    EXPECT_EQ(named, 1);
}
