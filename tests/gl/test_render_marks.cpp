// The fit's marks drawn (render/widget_marks.h, ui/fit_panel.h's fit_marks): an amber ring
// around every low-confidence widget and none elsewhere, and the Markers mode's green glyphs,
// counted in the pixels of an off-screen render of the bundled quadruped.
#include "core/document/document_fit.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/widget_style.h"
#include "support/test_support.h"
#include "ui/fit_panel.h"

#include <GLFW/glfw3.h>

using namespace rs;

namespace {

constexpr int kSize = 700;

bool amber(const unsigned char* p) { return p[0] > 220 && p[1] > 120 && p[1] < 185 && p[2] < 60; }
bool green(const unsigned char* p) { return p[0] < 90 && p[1] > 200 && p[2] > 80 && p[2] < 160; }

// Pixels of a colour within `r` pixels (a square) of `at`.
int count_near(const Image& img, glm::vec2 at, int r, bool (*is)(const unsigned char*)) {
    int n = 0;
    for (int y = std::max(0, int(at.y) - r); y < std::min(img.height, int(at.y) + r); ++y)
        for (int x = std::max(0, int(at.x) - r); x < std::min(img.width, int(at.x) + r); ++x)
            n += is(&img.rgba[(size_t(y) * img.width + x) * 4]);
    return n;
}
int count_all(const Image& img, bool (*is)(const unsigned char*)) { return count_near(img, {img.width / 2, img.height / 2}, kSize, is); }

}  // namespace

TEST(GlRenderMarks, LowConfidenceWidgetsGetAmberRingsAndMarkersGreenGlyphs) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GL tests run under Xvfb (scripts/test.sh starts it)";
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("quadruped")));
    ViewState view;
    view.camera.set_view(View::Side);
    view.camera.frame(doc.scene().bounds);
    const std::vector<int> low = low_confidence_widgets(doc);
    ASSERT_FALSE(low.empty()) << "the sample has no low-confidence widget to mark";
    GLFWwindow* window = create_gl_window(kSize, kSize, "marks test", false);
    {
        SceneRenderer renderer;
        renderer.set_mesh(doc.scene().mesh);
        DrawOptions draw;
        draw.show_grid = false;
        const Image plain = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, view.camera, kSize, kSize, draw);
        const WidgetMarks marks = fit_marks(doc, view);
        ASSERT_EQ(marks.low_confidence.size(), low.size());
        draw.marks = &marks;
        const Image marked = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, view.camera, kSize, kSize, draw);
        EXPECT_EQ(count_all(plain, amber), 0);  // amber means only "look here"
        const float ring = 2.3f * widget_radius(doc.scene().bounds, WidgetDef{}) / view.camera.pixel_size_at(doc.scene().bounds.center(), kSize);
        EXPECT_GT(ring, 4.0f);
        // A side view puts left and right on top of each other: one ring each way is enough.
        for (int i : low) {
            const glm::vec3 s = view.camera.project(doc.widgets().widgets[i].position, kSize, kSize);
            EXPECT_GE(count_near(marked, s, int(ring) + 3, amber), int(2.0f * ring)) << doc.widgets().widgets[i].def.name;
        }
        EXPECT_GT(count_all(marked, amber), int(low.size()) * int(2.0f * ring) / 2);
        // Hidden with the panel's checkbox: no ring.
        view.show_confidence = false;
        const WidgetMarks none = fit_marks(doc, view);
        draw.marks = &none;
        EXPECT_EQ(count_all(render_offscreen(renderer, doc.widgets(), doc.scene().bounds, view.camera, kSize, kSize, draw), amber), 0);

        // The Markers mode: a green diamond at each marker, none before.
        EXPECT_EQ(count_all(plain, green), 0);
        view.markers.start(doc);
        ASSERT_TRUE(view.markers.active());
        const WidgetMarks with_markers = fit_marks(doc, view);
        ASSERT_EQ(with_markers.markers.size(), 6u);
        draw.marks = &with_markers;
        const Image m = render_offscreen(renderer, doc.widgets(), doc.scene().bounds, view.camera, kSize, kSize, draw);
        for (const Marker& k : view.markers.markers())
            EXPECT_GE(count_near(m, view.camera.project(k.position, kSize, kSize), int(ring) + 4, green), int(2.0f * ring)) << k.label;
    }
    glfwDestroyWindow(window);
}
