// `rigstudio render` under Xvfb: the widget spheres appear where their projected positions
// say, in their side's colour, over the mesh.
#include "core/project/scene.h"
#include "render/camera.h"
#include "render/widget_style.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <cmath>
#include <memory>

using namespace rs;

namespace {

constexpr int kW = 1200, kH = 900;

// Widgets whose projected centre is clear of every other widget's disc, so the pixel there
// must be their own colour.
std::vector<int> unobstructed(const WidgetSet& set, const Camera& cam, const Bounds& b, int w, int h) {
    std::vector<glm::vec3> s;
    for (const Widget& x : set.widgets) s.push_back(cam.project(x.position, w, h));
    std::vector<int> out;
    for (size_t i = 0; i < s.size(); ++i) {
        bool clear = s[i].x > 4 && s[i].y > 4 && s[i].x < w - 4 && s[i].y < h - 4;
        for (size_t j = 0; j < s.size() && clear; ++j) {
            if (i == j) continue;
            const float r = widget_radius(b, set.widgets[j].def) * 1.6f / cam.pixel_size_at(set.widgets[j].position, h);
            clear = glm::length(glm::vec2(s[i]) - glm::vec2(s[j])) > r + 3.0f;
        }
        if (clear) out.push_back(int(i));
    }
    return out;
}

void check_render(const std::string& sample, const std::string& view_name, View view) {
    const std::string out = test::temp_dir() + "/shot.png";
    const auto r = test::run_rigstudio("render '" + bundled_sample(sample) + "' --out '" + out + "' --size " + std::to_string(kW) + "x" + std::to_string(kH) + " --view " + view_name + " --no-fit");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const test::PngImage png = test::load_png(out);
    ASSERT_EQ(png.w, kW);
    ASSERT_EQ(png.h, kH);

    // The bounds placement: the fit puts pivots right under their paws, where the link lines
    // to them cross the spots sampled below; the colours are what is tested here.
    OpenOptions bounds_only;
    bounds_only.fit = false;
    const Scene scene = open_scene(bundled_sample(sample), bounds_only);
    Camera cam;
    cam.set_view(view);
    cam.frame(scene.bounds);
    const std::vector<int> visible = unobstructed(scene.project.widgets, cam, scene.bounds, kW, kH);
    ASSERT_GE(visible.size(), 10u) << "too few widgets to check";
    int left = 0, right = 0;
    for (int i : visible) {
        const Widget& w = scene.project.widgets.widgets[i];
        // Sample inside the sphere but off its centre: a ring seen edge-on is a line through
        // the centre (and rightly in front of the sphere, as it wraps it).
        const glm::vec3 s = cam.project(w.position, kW, kH);
        const float r = widget_radius(scene.bounds, w.def) / cam.pixel_size_at(w.position, kH);
        ASSERT_GT(r, 3.0f);
        const glm::ivec3 c = png.at(int(std::lround(s.x + 0.3f * r)), int(std::lround(s.y - 0.5f * r)));
        SCOPED_TRACE(w.def.name + " at " + std::to_string(int(s.x)) + "," + std::to_string(int(s.y)));
        if (w.def.side == Side::Right) {
            // The mirrored side: pale pink.
            EXPECT_GT(c.r, 170);
            EXPECT_GT(c.g, 90);
            EXPECT_GT(c.b, 100);
            EXPECT_GT(c.r - c.g, 25);
            ++right;
        } else {
            // Editable (left, centre): saturated red.
            EXPECT_GT(c.r, 150);
            EXPECT_LT(c.g, 70);
            EXPECT_LT(c.b, 70);
            ++left;
        }
    }
    if (view != View::Side) {
        EXPECT_GT(left, 3);
        EXPECT_GT(right, 3);
    }
    // A corner is background: nothing drawn where nothing is.
    const glm::ivec3 corner = png.at(3, 3);
    EXPECT_NEAR(corner.r, 51, 3);
    EXPECT_NEAR(corner.g, 54, 3);
}

}  // namespace

TEST(Render, BipedFrontWidgetsWhereProjected) { check_render("biped", "front", View::Front); }
TEST(Render, QuadrupedPerspWidgetsWhereProjected) { check_render("quadruped", "persp", View::Persp); }
TEST(Render, QuadrupedSideWidgetsWhereProjected) { check_render("quadruped", "side", View::Side); }

TEST(Render, BadInputExitsOneWithAMessage) {
    const auto r = test::run_rigstudio("render /nonexistent/char.glb --out /tmp/x.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("/nonexistent/char.glb: no such file"), std::string::npos) << r.err;
}
