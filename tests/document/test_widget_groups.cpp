// Widget editing as in Rigify and mGear (issue #17, item 2), on the document with no display:
// a wrist carries its 20 finger widgets (and the right hand follows mirrored), a multiple
// selection moves as a group, a right widget alone drives its partner, a part (the fingers,
// the ears, the tail) is removed with its mirror side and brought back with Add part, and each
// of these is one undo step that restores the exact positions.
#include "core/document/document.h"
#include "core/widgets/widget_groups.h"
#include "support/test_support.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace rs;

namespace {

struct Widgets {
    Document doc;
    explicit Widgets(const char* sample) { EXPECT_TRUE(doc.open(bundled_sample(sample))) << doc.status(); }
    int find(const char* name) const { return doc.widgets().find(name); }
    std::vector<glm::vec3> positions() const {
        std::vector<glm::vec3> out;
        for (const Widget& w : doc.widgets().widgets) out.push_back(w.position);
        return out;
    }
    // A drag of `moving` by `delta` as the viewport makes it (one undo step).
    void drag(const std::vector<int>& moving, const glm::vec3& delta) {
        doc.begin_edit();
        for (int i = 1; i <= 5; ++i) doc.move_widgets(moving, delta * (float(i) / 5.0f));
        doc.end_edit();
    }
};

int count_module(const WidgetSet& set, const std::string& module) {
    int n = 0;
    for (const Widget& w : set.widgets) n += w.def.module == module;
    return n;
}

}  // namespace

TEST(WidgetGroups, TheWristCarriesItsFingersAndTheRightHandFollowsMirrored) {
    Widgets w("biped");
    const WidgetSet& set = w.doc.widgets();
    const int wrist = w.find("L_wrist_wdg");
    const std::vector<int> subtree = widget_subtree(set, wrist);
    EXPECT_EQ(count_module(set, "L_hand"), 20);
    EXPECT_EQ(subtree.size(), 21u);  // the wrist and every widget of the hand module
    for (int i : subtree) EXPECT_TRUE(i == wrist || set.widgets[i].def.module == "L_hand") << set.widgets[i].def.name;

    const std::vector<glm::vec3> before = w.positions();
    const glm::vec3 delta(0.03f, -0.05f, 0.02f);
    w.drag(widgets_to_move(set, {wrist}, true), delta);
    std::vector<bool> moved(set.size(), false);
    for (int i : subtree) {
        moved[i] = true;
        EXPECT_LT(glm::length(set.widgets[i].position - (before[i] + delta)), 1e-6f) << set.widgets[i].def.name;
        const int partner = set.mirror_of(i);
        ASSERT_GE(partner, 0) << set.widgets[i].def.name;
        moved[partner] = true;
        EXPECT_EQ(set.widgets[partner].position, mirror_point(set.widgets[i].position)) << set.widgets[partner].def.name;
    }
    for (size_t i = 0; i < set.size(); ++i) {
        if (!moved[i]) {
            EXPECT_EQ(set.widgets[i].position, before[i]) << set.widgets[i].def.name << " moved";
        }
    }

    w.doc.undo();  // the whole drag is one step
    EXPECT_EQ(w.positions(), before);
}

TEST(WidgetGroups, WithChildrenOffTheWristMovesAlone) {
    Widgets w("biped");
    const WidgetSet& set = w.doc.widgets();
    const int wrist = w.find("L_wrist_wdg"), index1 = w.find("L_index1_wdg");
    const std::vector<glm::vec3> before = w.positions();
    w.drag(widgets_to_move(set, {wrist}, false), glm::vec3(0.0f, 0.04f, 0.0f));
    EXPECT_NEAR(set.widgets[wrist].position.y - before[wrist].y, 0.04f, 1e-6f);
    EXPECT_EQ(set.widgets[index1].position, before[index1]);
    EXPECT_EQ(set.widgets[w.find("R_wrist_wdg")].position, mirror_point(set.widgets[wrist].position));
}

TEST(WidgetGroups, AGroupMovesTogetherAndAPairSelectedOnBothSidesMovesOnce) {
    Widgets w("biped");
    const WidgetSet& set = w.doc.widgets();
    const int lk = w.find("L_knee_wdg"), rk = w.find("R_knee_wdg"), elbow = w.find("L_elbow_wdg");
    const std::vector<int> moving = widgets_to_move(set, {lk, rk, elbow}, false);
    EXPECT_EQ(moving.size(), 2u);  // the right knee is set by the left one
    const std::vector<glm::vec3> before = w.positions();
    const glm::vec3 delta(0.01f, 0.0f, 0.06f);
    w.drag(moving, delta);
    EXPECT_LT(glm::length(set.widgets[lk].position - (before[lk] + delta)), 1e-6f);
    EXPECT_LT(glm::length(set.widgets[elbow].position - (before[elbow] + delta)), 1e-6f);
    EXPECT_EQ(set.widgets[rk].position, mirror_point(set.widgets[lk].position));
}

TEST(WidgetGroups, ARightWidgetAloneDrivesItsLeftPartner) {
    Widgets w("biped");
    const WidgetSet& set = w.doc.widgets();
    const int rw = w.find("R_wrist_wdg"), lw = w.find("L_wrist_wdg");
    const std::vector<glm::vec3> before = w.positions();
    const glm::vec3 delta(-0.02f, 0.03f, 0.01f);  // the right wrist outward (-X), up, forward
    w.drag(widgets_to_move(set, {rw}, true), delta);
    EXPECT_LT(glm::length(set.widgets[rw].position - (before[rw] + delta)), 1e-6f);
    EXPECT_EQ(set.widgets[lw].position, mirror_point(set.widgets[rw].position));
    const int r_index = w.find("R_index1_wdg");
    EXPECT_LT(glm::length(set.widgets[r_index].position - (before[r_index] + delta)), 1e-6f);  // its fingers too
}

TEST(WidgetGroups, RemovingTheFingersTakesTheMirrorSideBuildsAndUndoes) {
    Widgets w("biped");
    const size_t all = w.doc.widgets().size();
    const std::vector<glm::vec3> before = w.positions();
    std::vector<int> fingers;
    for (const char* f : {"L_thumb1_wdg", "L_index1_wdg", "L_middle1_wdg", "L_ring1_wdg", "L_pinky1_wdg"}) fingers.push_back(w.find(f));
    w.doc.remove_widgets(fingers);
    EXPECT_EQ(w.doc.widgets().size(), all - 40);  // 20 a hand, both hands
    EXPECT_EQ(count_module(w.doc.widgets(), "L_hand") + count_module(w.doc.widgets(), "R_hand"), 0);
    EXPECT_GE(w.find("L_wrist_wdg"), 0);
    ASSERT_TRUE(w.doc.build_rig()) << w.doc.status();  // a rig without hands
    w.doc.stop_weights();
    EXPECT_EQ(w.doc.rig()->find_control("L_index1_ctrl"), -1);
    EXPECT_GE(w.doc.rig()->find_control("L_armIk_ctrl"), 0);
    w.doc.edit_widgets();
    w.doc.undo();  // one step brings all 40 back, exactly
    EXPECT_EQ(w.doc.widgets().size(), all);
    EXPECT_EQ(w.positions(), before);
}

TEST(WidgetGroups, AMittenKeepsItsThumbAndStillBuilds) {
    Widgets w("biped");
    std::vector<int> fingers;
    for (const char* f : {"L_index1_wdg", "L_middle1_wdg", "L_ring1_wdg", "L_pinky1_wdg"}) fingers.push_back(w.find(f));
    w.doc.remove_widgets(fingers);
    EXPECT_EQ(count_module(w.doc.widgets(), "L_hand"), 4);
    EXPECT_EQ(count_module(w.doc.widgets(), "R_hand"), 4);
    ASSERT_TRUE(w.doc.build_rig()) << w.doc.status();
    w.doc.stop_weights();
    EXPECT_GE(w.doc.rig()->find_control("L_thumb1_ctrl"), 0);
    EXPECT_EQ(w.doc.rig()->find_control("R_index1_ctrl"), -1);
}

TEST(WidgetGroups, TheEarsAndTheTailComeOffAndAddPartBringsTheTailBack) {
    Widgets w("quadruped");
    const size_t all = w.doc.widgets().size();
    w.doc.remove_widgets({w.find("L_ear1_wdg"), w.find("C_tail1_wdg")});
    EXPECT_EQ(w.doc.widgets().size(), all - 6 - 7);  // both ears (3 each) and the 7 tail widgets
    EXPECT_EQ(w.find("R_earTip_wdg"), -1);
    EXPECT_EQ(w.find("C_tailTip_wdg"), -1);
    ASSERT_TRUE(w.doc.build_rig()) << w.doc.status();
    w.doc.stop_weights();
    EXPECT_EQ(w.doc.rig()->find_control("C_tail1_ctrl"), -1);
    w.doc.edit_widgets();
    w.doc.add_part("tail", "C_pelvis_wdg", "");  // back, under the pelvis
    EXPECT_GE(w.find("C_tail1_wdg"), 0) << w.doc.status();
    ASSERT_TRUE(w.doc.build_rig()) << w.doc.status();
    w.doc.stop_weights();
    EXPECT_GE(w.doc.rig()->find_control("C_tail1_ctrl"), 0);
}

TEST(WidgetGroups, WithMirroringOffOnlyTheSelectedSideGoes) {
    Widgets w("quadruped");
    w.doc.set_mirror(false);
    const size_t all = w.doc.widgets().size();
    w.doc.remove_widgets({w.find("L_ear1_wdg")});
    EXPECT_EQ(w.doc.widgets().size(), all - 3);
    EXPECT_GE(w.find("R_ear1_wdg"), 0);
}

// Rotating a group about its parent and scaling a chain (R and S in the view): the elbow's
// subtree turned a quarter about the shoulder keeps every distance to it, the right arm turns
// mirrored; scaled by 1.5 every offset from the shoulder grows by 1.5; a cancelled edit leaves
// the exact positions and no undo step.
TEST(WidgetGroups, TurnAboutTheParentAndScaleAChain) {
    Widgets w("biped");
    const WidgetSet& set = w.doc.widgets();
    const int shoulder = w.find("L_shoulder_wdg");
    const glm::vec3 pivot = set.widgets[shoulder].position;
    const std::vector<int> arm = widgets_to_move(set, {w.find("L_elbow_wdg")}, true);
    ASSERT_EQ(arm.size(), 22u);
    const std::vector<glm::vec3> before = w.positions();
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), pivot) * glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                           glm::translate(glm::mat4(1.0f), -pivot);
    w.doc.begin_edit();
    w.doc.transform_widgets(arm, turn);
    w.doc.end_edit();
    for (int i : arm) {
        const glm::vec3 was = before[i] - pivot, now = set.widgets[i].position - pivot;
        EXPECT_LT(glm::length(now - glm::vec3(-was.y, was.x, was.z)), 1e-5f) << set.widgets[i].def.name;
        EXPECT_EQ(set.widgets[set.mirror_of(i)].position, mirror_point(set.widgets[i].position));
    }
    EXPECT_EQ(set.widgets[shoulder].position, pivot);
    w.doc.undo();
    EXPECT_EQ(w.positions(), before);

    const glm::mat4 longer = glm::translate(glm::mat4(1.0f), pivot) * glm::scale(glm::mat4(1.0f), glm::vec3(1.5f)) *
                             glm::translate(glm::mat4(1.0f), -pivot);
    w.doc.begin_edit();
    w.doc.transform_widgets(arm, longer);
    w.doc.end_edit();
    for (int i : arm) EXPECT_LT(glm::length((set.widgets[i].position - pivot) - 1.5f * (before[i] - pivot)), 1e-5f);
    w.doc.undo();

    w.doc.begin_edit();  // cancelled: back exactly, and nothing to undo
    w.doc.transform_widgets(arm, turn);
    w.doc.cancel_edit();
    EXPECT_EQ(w.positions(), before);
    w.doc.undo();  // undoes nothing further (the history's two steps were undone above)
    EXPECT_EQ(w.positions(), before);
}
