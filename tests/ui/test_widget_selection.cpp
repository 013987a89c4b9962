// The widget selection (issue #17, item 2): click replaces, Shift+click adds, Ctrl+click
// toggles, a box selects the widgets it encloses, and a selection made elsewhere (the list,
// a guide check) becomes the whole selection.
#include "core/document/document.h"
#include "support/test_support.h"
#include "ui/widget_selection.h"

#include <algorithm>

using namespace rs;

namespace {

constexpr int kW = 1200, kH = 800;

struct Open {
    Document doc;
    ViewState view;
    Open() {
        EXPECT_TRUE(doc.open(bundled_sample("biped"))) << doc.status();
        view.camera.set_view(View::Front);
        view.camera.frame(doc.scene().bounds);
    }
    int find(const char* name) const { return doc.widgets().find(name); }
    std::vector<int> selection() const { return selected_widgets(view, doc.widgets()); }
};

}  // namespace

TEST(WidgetSelection, ClickShiftAndCtrl) {
    Open o;
    const WidgetSet& set = o.doc.widgets();
    const int a = o.find("L_elbow_wdg"), b = o.find("L_knee_wdg"), c = o.find("C_head_wdg");
    select_widget(o.view, set, a, SelectMode::Replace);
    select_widget(o.view, set, b, SelectMode::Add);
    select_widget(o.view, set, c, SelectMode::Add);
    EXPECT_EQ(o.selection(), (std::vector<int>{a, b, c}));
    EXPECT_EQ(o.view.selected_widget, c);  // the last chosen is active
    select_widget(o.view, set, b, SelectMode::Toggle);
    EXPECT_EQ(o.selection(), (std::vector<int>{a, c}));
    select_widget(o.view, set, c, SelectMode::Toggle);
    EXPECT_EQ(o.view.selected_widget, a);
    select_widget(o.view, set, b, SelectMode::Replace);
    EXPECT_EQ(o.selection(), (std::vector<int>{b}));
    select_widget(o.view, set, -1, SelectMode::Add);  // Shift+click on nothing keeps it
    EXPECT_EQ(o.selection().size(), 1u);
    select_widget(o.view, set, -1, SelectMode::Replace);
    EXPECT_TRUE(o.selection().empty());
    EXPECT_EQ(o.view.selected_widget, -1);
    o.view.selected_widget = c;  // chosen in the list
    EXPECT_EQ(o.selection(), (std::vector<int>{c}));
}

TEST(WidgetSelection, ABoxSelectsWhatItEncloses) {
    Open o;
    const WidgetSet& set = o.doc.widgets();
    // A box around the left hand in the front view: every hand widget and the wrist, nothing of the body.
    glm::vec2 lo(1e9f), hi(-1e9f);
    std::vector<int> hand;
    for (size_t i = 0; i < set.size(); ++i)
        if (set.widgets[i].def.module == "L_hand" || set.widgets[i].def.name == "L_wrist_wdg") {
            hand.push_back(int(i));
            const glm::vec2 p(o.view.camera.project(set.widgets[i].position, kW, kH));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    ASSERT_EQ(hand.size(), 21u);
    select_widgets_in_box(o.view, set, o.view.camera, hi + 2.0f, lo - 2.0f, kW, kH, SelectMode::Replace);  // dragged either way
    std::vector<int> got = o.selection();
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, hand);
    // Shift adds another box; Ctrl toggles the hand back out.
    const glm::vec2 head(o.view.camera.project(set.widgets[o.find("C_head_wdg")].position, kW, kH));
    select_widgets_in_box(o.view, set, o.view.camera, head - 1.0f, head + 1.0f, kW, kH, SelectMode::Add);
    EXPECT_EQ(o.selection().size(), 22u);
    select_widgets_in_box(o.view, set, o.view.camera, lo - 2.0f, hi + 2.0f, kW, kH, SelectMode::Toggle);
    EXPECT_EQ(o.selection(), (std::vector<int>{o.find("C_head_wdg")}));
}
