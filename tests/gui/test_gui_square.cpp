// A user opening a character modelled turned 30 degrees about up (the makehuman body, arms out,
// as an OBJ): the app squares it (core/geom/mirror_yaw.h) and says so in the status bar. Seen
// from the top (7), the skin's long axis (its arms) runs across the view within 4 degrees,
// where the file has it 30 degrees off; the saved project keeps the yaw and the widgets fitted as opening the
// file fits them.
#include "core/geom/mirror_yaw.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <cmath>
#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

constexpr float kDegrees = 180.0f / 3.14159265f;

// The angle (degrees, -90 to 90) of the principal axis of a set of points in a plane, from
// their second moments: atan2(2 sxy, sxx - syy) / 2.
float long_axis(const std::vector<glm::vec2>& points) {
    glm::vec2 mean(0.0f);
    for (const glm::vec2& p : points) mean += p / float(points.size());
    double sxx = 0.0, syy = 0.0, sxy = 0.0;
    for (const glm::vec2& p : points) {
        const glm::vec2 d = p - mean;
        sxx += double(d.x * d.x), syy += double(d.y * d.y), sxy += double(d.x * d.y);
    }
    return 0.5f * float(std::atan2(2.0 * sxy, sxx - syy)) * kDegrees;
}


}  // namespace

TEST(GuiSquare, ACharacterModelledTurnedOpensSquareAndTheProjectKeepsTheYaw) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    RS_REQUIRE_SHARED_ASSET(body, "makehuman_body.obj");
    const std::string mesh = test::moved_obj(body, [](glm::vec3 p) { return yawed(p, 30.0f); }, "turned30");
    // The file's own arms, seen from above: 30 degrees off its X axis.
    OpenOptions as_file;
    as_file.axes = Axes{};  // axes given: nothing is turned
    std::vector<glm::vec2> file_xz;
    for (const glm::vec3& p : open_scene(mesh, as_file).mesh.positions) file_xz.emplace_back(p.x, p.z);
    EXPECT_NEAR(std::fabs(long_axis(file_xz)), 30.0f, 3.0f);

    const std::string dir = fs::path(mesh).parent_path().string();
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    const auto opened = s.app.seen_or_wait("rigstudio: Opened ");
    ASSERT_TRUE(opened.has_value());
    EXPECT_NE(opened->find("turned -30.00 degrees about up to put it square"), std::string::npos) << *opened;
    s.move({900, 400});  // off the panels
    s.press("7");
    s.press("F12");
    const auto shot = s.app.nth_line("rigstudio: screenshot ", 1);
    ASSERT_TRUE(shot.has_value());
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 1).has_value());
    s.quit();

    std::vector<glm::vec2> skin;
    for (const glm::ivec2& p : test::skin_pixels(test::load_png(shot->substr(std::string("rigstudio: screenshot ").size())), int(kPanelWidth) + 4))
        skin.emplace_back(p);
    ASSERT_GT(skin.size(), 2000u);
    const float angle = long_axis(skin);
    std::printf("the skin's long axis seen from the top: %.2f degrees off the view's horizontal\n", angle);
    // Square, the skin is mirror-symmetric and its long axis across the view, but the widgets
    // drawn over it hide it unevenly (the left ones pink, the right red): 2 degrees measured.
    EXPECT_LT(std::fabs(angle), 4.0f);

    const Project saved = load_project(dir + "/" + fs::path(mesh).stem().string() + ".rig.json");
    EXPECT_NEAR(saved.yaw, -30.0f, 0.01f);
    EXPECT_LT(test::worst_widget_gap(saved, open_scene(mesh).project), 1e-5f);
}
