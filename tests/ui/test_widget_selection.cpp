// The widget selection (issue #17, item 2): click replaces, Shift+click adds, Ctrl+click
// toggles, a box selects the widgets it encloses, and a selection made elsewhere (the list,
// a guide check) becomes the whole selection.
#include "core/document/document.h"
#include "support/test_support.h"
#include "ui/widget_picking.h"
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

// Picking (item 5): where a foot's pivots overlap its paw in the side view, a click takes the
// joint even when a pivot is nearer the eye, and clicks again on the spot go through them all.
TEST(WidgetSelection, JointsBeforePivotsAndRepeatedClicksCycle) {
    Document doc;
    ASSERT_TRUE(doc.open(bundled_sample("quadruped"))) << doc.status();
    Camera camera;
    camera.set_view(View::Side);
    camera.frame(doc.scene().bounds);
    const WidgetSet& set = doc.widgets();
    // As on the horse: the banks on the paw's spot in the side view, the outer one nearer
    // the eye (the sample's sit 15 px below it).
    for (const char* leg : {"hind", "front"}) {
        const glm::vec3 paw = set.widgets[set.find(std::string("L_") + leg + "Paw_wdg")].position;
        doc.set_widget_position(set.find(std::string("L_") + leg + "BankOut_wdg"), paw + glm::vec3(0.03f, 0.0f, 0.0f));
        doc.set_widget_position(set.find(std::string("L_") + leg + "BankIn_wdg"), paw - glm::vec3(0.03f, 0.0f, 0.0f));
    }
    int overlaps = 0, pivot_nearer = 0;
    auto contains = [](const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); };
    for (size_t i = 0; i < set.size(); ++i) {
        if (set.widgets[i].def.pivot_only) continue;
        for (size_t k = 0; k < set.size(); ++k) {
            if (!set.widgets[k].def.pivot_only) continue;
            // A pixel on the way from the joint to the pivot that both spheres cover, if any.
            const glm::vec2 a(camera.project(set.widgets[i].position, kW, kH)), b(camera.project(set.widgets[k].position, kW, kH));
            std::vector<int> under;
            for (float t = 0.0f; t <= 1.0f && !(contains(under, int(i)) && contains(under, int(k))); t += 0.05f)
                under = widgets_under(set, doc.scene().bounds, camera, glm::mix(a, b, t), kW, kH);
            if (!(contains(under, int(i)) && contains(under, int(k)))) continue;
            ++overlaps;
            EXPECT_FALSE(set.widgets[under.front()].def.pivot_only) << set.widgets[i].def.name << " / " << set.widgets[k].def.name;
            for (size_t n = 1; n < under.size(); ++n)  // joints, then pivots
                EXPECT_LE(set.widgets[under[n - 1]].def.pivot_only, set.widgets[under[n]].def.pivot_only);
            pivot_nearer += camera.project(set.widgets[k].position, kW, kH).z < camera.project(set.widgets[under.front()].position, kW, kH).z;
            // Clicking again and again visits every one once, then wraps.
            std::vector<int> seen{under.front()};
            for (size_t n = 1; n < under.size(); ++n) seen.push_back(next_under(under, seen.back()));
            std::vector<int> sorted = seen, expected = under;
            std::sort(sorted.begin(), sorted.end());
            std::sort(expected.begin(), expected.end());
            EXPECT_EQ(sorted, expected);
            EXPECT_EQ(next_under(under, seen.back()), under.front());
        }
    }
    EXPECT_GE(overlaps, 4);      // both banks of both left paws (and their right partners)
    EXPECT_GE(pivot_nearer, 1);  // a pivot in front of its joint: depth alone would take the pivot
}
