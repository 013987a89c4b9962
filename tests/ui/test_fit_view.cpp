// The fitting view state: picking a marker under the cursor, the Markers mode leaving itself
// when the widgets change under it, and the marks the viewport is asked to draw.
#include "core/document/document.h"
#include "core/document/document_fit.h"
#include "support/test_support.h"
#include "ui/fit_panel.h"
#include "ui/marker_mode.h"
#include "ui/view_state.h"

using namespace rs;

TEST(FitView, PickMarkerFindsTheMarkerUnderTheCursorAndNothingAway) {
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("biped")));
    ViewState view;
    view.follow(doc);
    const std::vector<Marker> markers = make_markers(doc.widgets());
    ASSERT_EQ(markers.size(), 8u);
    const int w = 1280, h = 800;
    for (size_t i = 0; i < markers.size(); ++i) {
        const glm::vec3 s = view.camera.project(markers[i].position, w, h);
        // A few pixels off its centre still picks it: the nearest marker within 12 pixels.
        EXPECT_EQ(pick_marker(markers, view.camera, glm::vec2(s) + glm::vec2(3.0f, -2.0f), w, h), int(i)) << markers[i].label;
    }
    EXPECT_EQ(pick_marker(markers, view.camera, {5.0f, 5.0f}, w, h), -1);
}

TEST(FitView, MarkerModeEndsWhenTheWidgetsChangeUnderIt) {
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("quadruped")));
    ViewState view;
    view.markers.start(doc);
    ASSERT_TRUE(view.markers.active());
    EXPECT_EQ(fit_marks(doc, view).markers.size(), 6u);
    view.markers.follow(doc);
    EXPECT_TRUE(view.markers.active());  // nothing changed
    const int knee = doc.widgets().find("L_stifle_wdg");
    doc.set_widget_position(knee, doc.widgets().widgets[knee].position + glm::vec3(0.0f, 0.01f, 0.0f));
    view.markers.follow(doc);
    EXPECT_FALSE(view.markers.active());
    EXPECT_TRUE(fit_marks(doc, view).markers.empty());
}

TEST(FitView, RingsGoOnTheLowConfidenceWidgetsOnly) {
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("quadruped")));
    ViewState view;
    const std::vector<int> low = low_confidence_widgets(doc);
    ASSERT_FALSE(low.empty());
    const WidgetMarks marks = fit_marks(doc, view);
    ASSERT_EQ(marks.low_confidence.size(), low.size());
    for (size_t k = 0; k < low.size(); ++k) {
        EXPECT_EQ(marks.low_confidence[k], doc.widgets().widgets[low[k]].position);
        EXPECT_LT(doc.scene().fit.confidence.at(doc.widgets().widgets[low[k]].def.name), kLowConfidence);
    }
    size_t below = 0;
    for (const auto& [name, c] : doc.scene().fit.confidence) below += c < kLowConfidence;
    EXPECT_EQ(below, low.size());
    view.show_confidence = false;
    EXPECT_TRUE(fit_marks(doc, view).low_confidence.empty());
    doc.build_rig();  // the rig mode draws controls, not widget marks
    doc.stop_weights();
    view.show_confidence = true;
    EXPECT_TRUE(fit_marks(doc, view).low_confidence.empty());
}
