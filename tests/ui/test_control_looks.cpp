// IK/FK clarity in the view (issue #17, item 3): the inactive side of each limb is dimmed, or
// hidden when the View menu says so, and a hidden control cannot be picked; H hides them all.
#include "core/document/document.h"
#include "core/document/ikfk_grab.h"
#include "render/rig_drawing.h"
#include "support/test_support.h"
#include "ui/control_looks.h"
#include "ui/control_picking.h"

using namespace rs;

TEST(ControlLooks, InactiveDimmedOrHiddenAndHiddenIsNotPicked) {
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("biped"))) << doc.status();
    ASSERT_TRUE(doc.build_rig()) << doc.status();
    doc.stop_weights();
    ViewState view;
    const Rig& rig = *doc.rig();
    const int arm_ik = rig.find_control("L_armIk_ctrl"), leg_ik = rig.find_control("L_legIk_ctrl");
    std::vector<ControlLook> looks = control_looks(doc, view);
    ASSERT_EQ(looks.size(), rig.controls.size());
    const std::vector<bool> inactive = inactive_controls(rig, doc.pose());
    int dimmed_count = 0;
    for (size_t c = 0; c < looks.size(); ++c) {
        EXPECT_EQ(looks[c], inactive[c] ? ControlLook::Dimmed : ControlLook::Normal) << rig.controls[c].name;
        dimmed_count += looks[c] == ControlLook::Dimmed;
    }
    EXPECT_EQ(dimmed_count, 12);
    EXPECT_EQ(looks[arm_ik], ControlLook::Dimmed);  // the arm starts in FK
    EXPECT_EQ(looks[leg_ik], ControlLook::Normal);  // the leg in IK

    // A point on the arm's IK box, seen from the front: picked while dimmed, not while hidden.
    Camera camera;
    camera.set_view(View::Front);
    camera.frame(doc.scene().bounds);
    std::vector<glm::vec3> segments;
    control_curve_segments(rig.controls[arm_ik], doc.rig_state().world[rig.controls[arm_ik].node], segments);
    int picked_dimmed = 0, picked_hidden = 0;
    for (size_t i = 0; i + 1 < segments.size(); i += 2) {
        const glm::vec2 at(camera.project(glm::mix(segments[i], segments[i + 1], 0.5f), 1200, 800));
        picked_dimmed += pick_control(rig, doc.rig_state(), camera, at, 1200, 800, 8.0f, &looks) == arm_ik;
    }
    view.hide_inactive = true;
    looks = control_looks(doc, view);
    EXPECT_EQ(looks[arm_ik], ControlLook::Hidden);
    for (size_t i = 0; i + 1 < segments.size(); i += 2) {
        const glm::vec2 at(camera.project(glm::mix(segments[i], segments[i + 1], 0.5f), 1200, 800));
        picked_hidden += pick_control(rig, doc.rig_state(), camera, at, 1200, 800, 8.0f, &looks) == arm_ik;
    }
    EXPECT_GT(picked_dimmed, int(segments.size() / 4));
    EXPECT_EQ(picked_hidden, 0);

    // The dimmed colour is the side's colour most of the way to grey.
    const glm::vec4 left = control_color(rig.controls[arm_ik], false), dim = dimmed(left);
    EXPECT_LT(dim.b, left.b - 0.4f);
    EXPECT_EQ(dim.a, left.a);

    view.show_controls = false;  // H: the posed mesh alone
    looks = control_looks(doc, view);
    for (ControlLook l : looks) EXPECT_EQ(l, ControlLook::Hidden);
}

// X-ray per mode (item 7): turned off while posing, it is still on back in the widgets, where
// it hides nothing; the widgets' own setting is the project's and comes back when posing again.
TEST(ControlLooks, XrayIsKeptPerMode) {
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("biped"))) << doc.status();
    ViewState view;
    const bool widgets_xray = view.xray(doc);
    EXPECT_EQ(widgets_xray, doc.scene().project.options.xray);
    ASSERT_TRUE(doc.build_rig()) << doc.status();
    doc.stop_weights();
    const bool pose_xray = view.xray(doc);
    view.toggle_xray(doc);  // X while posing
    EXPECT_EQ(view.xray(doc), !pose_xray);
    EXPECT_EQ(doc.scene().project.options.xray, widgets_xray);
    doc.edit_widgets();  // Tab: the widgets' x-ray as it was
    EXPECT_EQ(view.xray(doc), widgets_xray);
    view.toggle_xray(doc);
    EXPECT_EQ(doc.scene().project.options.xray, !widgets_xray);
    doc.show_rig();
    EXPECT_EQ(view.xray(doc), !pose_xray);  // posing kept its own
}
