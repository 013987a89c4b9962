// Picking widgets under the cursor and dragging them in the view plane or into the middle of a
// limb, with the camera the view frames on a freshly opened document.
#include "core/document/document.h"
#include "core/geom/ray.h"
#include "support/test_support.h"
#include "ui/view_state.h"
#include "ui/widget_picking.h"

using namespace rs;

namespace {
struct Opened {
    Document doc;
    ViewState view;
    explicit Opened(const std::string& name) {
        EXPECT_TRUE(doc.open(bundled_sample(name))) << doc.status();
        view.follow(doc);  // as the app's first frame: the perspective view, framed
    }
    glm::vec3 pos(const std::string& name) const { return doc.widgets().widgets[doc.widgets().find(name)].position; }
};
}  // namespace

TEST(WidgetPicking, PickingFindsTheWidgetUnderItsProjection) {
    Opened o("quadruped");
    const Camera& camera = o.view.camera;
    const int w = 1000, h = 700;
    const WidgetSet& set = o.doc.widgets();
    int checked = 0;
    for (const char* name : {"C_head_wdg", "L_hock_wdg", "C_tailTip_wdg"}) {
        const int i = set.find(name);
        const glm::vec3 s = camera.project(set.widgets[i].position, w, h);
        const int picked = pick_widget(set, o.doc.scene().bounds, camera, glm::vec2(s), w, h);
        // The nearest widget to the eye at that pixel: the target itself, or one in front of it.
        ASSERT_GE(picked, 0);
        EXPECT_LE(camera.project(set.widgets[picked].position, w, h).z, s.z + 1e-6f);
        checked += picked == i;
    }
    EXPECT_GE(checked, 2);
    EXPECT_EQ(pick_widget(set, o.doc.scene().bounds, camera, {2.0f, 2.0f}, w, h), -1);  // empty corner
}

TEST(WidgetPicking, DragKeepsDepthAndSnapGoesToTheMiddleOfTheLimb) {
    Opened o("biped");
    o.view.set_view(View::Front, o.doc);
    const Camera& camera = o.view.camera;
    const Mesh& mesh = o.doc.scene().mesh;
    const int w = 800, h = 800;
    const glm::vec3 anchor = o.pos("L_knee_wdg");
    const glm::vec3 s = camera.project(anchor, w, h);
    const glm::vec3 moved = drag_position(mesh, camera, anchor, glm::vec2(s) + glm::vec2(10, -20), w, h, false);
    EXPECT_NEAR(moved.z, anchor.z, 2e-5f);  // front view: the view plane is z = const (float unprojection)
    EXPECT_NEAR(camera.project(moved, w, h).x, s.x + 10, 0.01f);
    // Snap: the ray through the knee's pixel enters and leaves the thigh; the widget goes halfway.
    const glm::vec3 snapped = drag_position(mesh, camera, anchor, glm::vec2(s), w, h, true);
    const Ray ray = camera.pixel_ray(s.x, s.y, w, h);
    std::vector<float> hits = ray_hits(mesh, ray);
    ASSERT_GE(hits.size(), 2u);
    EXPECT_NEAR(glm::dot(snapped - ray.origin, ray.direction), 0.5f * (hits[0] + hits[1]), 1e-4f);
    EXPECT_LT(snapped.z, ray.origin.z + 1.0f);
    // The sample's leg is about 0.1 m deep; the middle is within it, near its centre line.
    EXPECT_NEAR(snapped.z, 0.0f, 0.05f);
}

// The view keeps its own state: a new mesh reframes it and clears the widget highlight, and a
// highlight past the widgets' end (after an undo of an added part) is dropped.
TEST(WidgetPicking, TheViewFollowsTheDocument) {
    Opened o("biped");
    const size_t before = o.doc.widgets().size();
    o.doc.add_part("tail", "C_hips_wdg", "tail");
    ASSERT_GT(o.doc.widgets().size(), before);
    o.view.selected_widget = int(o.doc.widgets().size()) - 1;
    o.doc.undo();
    o.view.follow(o.doc);
    EXPECT_EQ(o.view.selected_widget, -1);
    o.view.selected_widget = 3;
    o.view.camera.distance *= 5.0f;
    const float framed = [&] { Camera c; c.set_view(View::Persp); c.frame(o.doc.scene().bounds); return c.distance; }();
    ASSERT_TRUE(o.doc.open(bundled_sample("biped")));
    o.view.follow(o.doc);
    EXPECT_EQ(o.view.selected_widget, -1);
    EXPECT_FLOAT_EQ(o.view.camera.distance, framed);
}
