// Markers as constraints (core/fit/fit_markers.h) on the bundled characters: a moved wrist turns
// the hand with the forearm, a raised groin carries the body and leaves the knees and feet on
// their markers, a moved quadruped foot re-places its leg inside the mesh, unmoved markers
// change nothing, and left and right stay exact mirror images.
#include "core/fit/auto_fit.h"
#include "core/fit/fit_markers.h"
#include "core/geom/inside_mesh.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cmath>

namespace {

using namespace rs;

int marker_of(const std::vector<Marker>& markers, const std::string& widget) {
    for (size_t i = 0; i < markers.size(); ++i)
        if (markers[i].widget == widget) return int(i);
    return -1;
}

glm::vec3 at(const WidgetSet& set, const std::string& name) { return set.widgets[set.find(name)].position; }

void expect_exact_mirror(const WidgetSet& set) {
    for (size_t i = 0; i < set.size(); ++i) {
        const Widget& w = set.widgets[i];
        const int m = set.mirror_of(int(i));
        if (w.def.side == Side::Left && m >= 0) { EXPECT_EQ(set.widgets[m].position, mirror_point(w.position)) << w.def.name; }
        if (w.def.side == Side::Center) { EXPECT_EQ(w.position.x, 0.0f) << w.def.name; }
    }
}

// Every widget of the modules listed is bit-identical in the two sets.
void expect_modules_unchanged(const WidgetSet& a, const WidgetSet& b, const std::vector<std::string>& modules) {
    for (size_t i = 0; i < a.size(); ++i)
        for (const std::string& m : modules)
            if (a.widgets[i].def.module == m) { EXPECT_EQ(a.widgets[i].position, b.widgets[i].position) << a.widgets[i].def.name; }
}

TEST(FitMarkers, MixamoLandmarksAtTheFittedWidgets) {
    const Scene biped = open_scene(bundled_sample("biped"));
    const std::vector<Marker> b = make_markers(biped.project.widgets);
    ASSERT_EQ(b.size(), 8u);  // chin, groin, elbows, wrists, knees
    for (const char* w : {"C_jawEnd_wdg", "C_hips_wdg", "L_elbow_wdg", "R_elbow_wdg", "L_wrist_wdg", "R_wrist_wdg", "L_knee_wdg", "R_knee_wdg"}) {
        const int i = marker_of(b, w);
        ASSERT_GE(i, 0) << w;
        EXPECT_EQ(b[i].position, at(biped.project.widgets, w)) << w;
    }
    const Scene dog = open_scene(bundled_sample("quadruped"));
    const std::vector<Marker> q = make_markers(dog.project.widgets);
    ASSERT_EQ(q.size(), 6u);  // chin, four feet, tail root
    for (const char* w : {"C_jawEnd_wdg", "L_frontPaw_wdg", "R_frontPaw_wdg", "L_hindPaw_wdg", "R_hindPaw_wdg", "C_tail1_wdg"})
        EXPECT_GE(marker_of(q, w), 0) << w;
}

TEST(FitMarkers, UnmovedMarkersLeaveEveryWidgetUnchanged) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Scene scene = open_scene(bundled_sample(sample));
        WidgetSet set = scene.project.widgets;
        EXPECT_TRUE(fit_markers(set, scene.mesh, make_markers(set)).empty()) << sample;
        for (size_t i = 0; i < set.size(); ++i)
            EXPECT_EQ(set.widgets[i].position, scene.project.widgets.widgets[i].position) << sample << " " << set.widgets[i].def.name;
    }
}

TEST(FitMarkers, MovedWristTurnsTheHandWithTheForearm) {
    const Scene scene = open_scene(bundled_sample("biped"));
    const float h = scene.bounds.size().y;
    const WidgetSet before = scene.project.widgets;
    WidgetSet set = before;
    std::vector<Marker> markers = make_markers(set);
    const int wrist = marker_of(markers, "L_wrist_wdg");
    const glm::vec3 target = markers[wrist].position + glm::vec3(0.0f, -0.05f * h, 0.03f * h);
    move_marker(markers, set, wrist, target);
    // The right wrist's marker follows as the exact mirror image.
    EXPECT_EQ(markers[marker_of(markers, "R_wrist_wdg")].position, mirror_point(target));
    const std::vector<std::string> moved = fit_markers(set, scene.mesh, markers);
    EXPECT_EQ(at(set, "L_wrist_wdg"), target);
    EXPECT_EQ(at(set, "R_wrist_wdg"), mirror_point(target));
    // The elbow is a marker that did not move, so the forearm turns about it: the hand's
    // widgets keep their distance to the wrist (times the forearm's stretch) and their angle
    // to the forearm.
    const glm::vec3 e = at(set, "L_elbow_wdg");
    EXPECT_EQ(e, at(before, "L_elbow_wdg"));
    const glm::vec3 w0 = at(before, "L_wrist_wdg"), w1 = target;
    const float stretch = glm::length(w1 - e) / glm::length(w0 - e);
    int hand = 0;
    for (size_t i = 0; i < set.size(); ++i) {
        if (set.widgets[i].def.module != "L_hand") continue;
        ++hand;
        const glm::vec3 d0 = before.widgets[i].position - w0, d1 = set.widgets[i].position - w1;
        EXPECT_NEAR(glm::length(d1), stretch * glm::length(d0), 1e-4f * h) << set.widgets[i].def.name;
        const float cos0 = glm::dot(glm::normalize(d0), glm::normalize(w0 - e));
        const float cos1 = glm::dot(glm::normalize(d1), glm::normalize(w1 - e));
        EXPECT_NEAR(cos1, cos0, 1e-4f) << set.widgets[i].def.name;
        EXPECT_GT(glm::length(set.widgets[i].position - before.widgets[i].position), 0.02f * h) << set.widgets[i].def.name << " did not follow";
    }
    EXPECT_EQ(hand, 20);  // five fingers of four widgets
    EXPECT_EQ(moved.size(), 2u * (1 + 20));  // the wrist and the hand, both sides
    expect_exact_mirror(set);
    expect_modules_unchanged(before, set, {"C_root", "C_spine", "C_neck", "L_leg", "R_leg"});
    EXPECT_EQ(at(set, "L_shoulder_wdg"), at(before, "L_shoulder_wdg"));
}

TEST(FitMarkers, LockedWidgetsStayPut) {
    const Scene scene = open_scene(bundled_sample("biped"));
    WidgetSet set = scene.project.widgets;
    set_locked(set, set.find("L_index1_wdg"), true);
    std::vector<Marker> markers = make_markers(set);
    const int wrist = marker_of(markers, "L_wrist_wdg");
    move_marker(markers, set, wrist, markers[wrist].position + glm::vec3(0.0f, -0.04f * scene.bounds.size().y, 0.0f));
    fit_markers(set, scene.mesh, markers);
    EXPECT_EQ(at(set, "L_index1_wdg"), at(scene.project.widgets, "L_index1_wdg"));
    EXPECT_EQ(at(set, "R_index1_wdg"), at(scene.project.widgets, "R_index1_wdg"));
    EXPECT_NE(at(set, "L_index2_wdg"), at(scene.project.widgets, "L_index2_wdg"));  // its children still follow the wrist
}

TEST(FitMarkers, RaisedGroinCarriesTheBodyAndKeepsKneesAndFeet) {
    const Scene scene = open_scene(bundled_sample("biped"));
    const float h = scene.bounds.size().y;
    const WidgetSet before = scene.project.widgets;
    WidgetSet set = before;
    std::vector<Marker> markers = make_markers(set);
    const int groin = marker_of(markers, "C_hips_wdg");
    const glm::vec3 lift(0.0f, 0.03f * h, 0.0f);
    move_marker(markers, set, groin, markers[groin].position + lift);
    fit_markers(set, scene.mesh, markers);
    EXPECT_EQ(at(set, "C_hips_wdg"), at(before, "C_hips_wdg") + lift);
    // The spine and the leg roots go up with it (the hips from the groin)...
    for (const char* w : {"C_spine2_wdg", "C_chest_wdg", "L_hip_wdg", "L_clavicle_wdg"}) {
        const glm::vec3 d = at(set, w) - at(before, w);
        EXPECT_NEAR(d.y, lift.y, 1e-5f * h) << w;
        EXPECT_NEAR(glm::length(glm::vec2(d.x, d.z)), 0.0f, 1e-5f * h) << w;
    }
    // ...while the other markers and the feet on the ground stay where they are.
    for (const char* w : {"L_knee_wdg", "L_elbow_wdg", "L_wrist_wdg", "C_jawEnd_wdg", "L_ankle_wdg", "L_toe_wdg", "L_heel_wdg"})
        EXPECT_EQ(at(set, w), at(before, w)) << w;
    // The neck, between the raised chest and the chin that stayed, is shorter.
    EXPECT_LT(glm::length(at(set, "C_jawEnd_wdg") - at(set, "C_chest_wdg")),
              glm::length(at(before, "C_jawEnd_wdg") - at(before, "C_chest_wdg")) - 0.02f * h);
    expect_exact_mirror(set);
}

TEST(FitMarkers, MovedFootReplacesTheLegInsideTheMesh) {
    const Scene scene = open_scene(bundled_sample("quadruped"));
    const float len = scene.bounds.size().z;
    const WidgetSet before = scene.project.widgets;
    WidgetSet set = before;
    std::vector<Marker> markers = make_markers(set);
    const int paw = marker_of(markers, "L_frontPaw_wdg");
    const glm::vec3 target = markers[paw].position + glm::vec3(0.0f, 0.0f, 0.04f * len);
    move_marker(markers, set, paw, target);
    fit_markers(set, scene.mesh, markers);
    EXPECT_EQ(at(set, "L_frontPaw_wdg"), target);
    EXPECT_EQ(at(set, "L_shoulder_wdg"), at(before, "L_shoulder_wdg"));  // the limb's root stays
    const InsideMesh inside(scene.mesh);
    for (const char* w : {"L_elbow_wdg", "L_carpus_wdg", "L_frontToe_wdg"}) {
        EXPECT_GT(at(set, w).z - at(before, w).z, 0.005f * len) << w << " did not follow the foot forward";
        if (std::string(w) != "L_frontToe_wdg") { EXPECT_TRUE(inside.inside(at(set, w))) << w; }
    }
    expect_exact_mirror(set);
    expect_modules_unchanged(before, set, {"C_spine", "C_neck", "C_tail", "L_hindLeg", "R_hindLeg"});
}

TEST(FitMarkers, NoMarkersForOtherTemplates) {
    WidgetSet set;
    set.widgets.push_back({});
    set.widgets[0].def.name = "C_blob_wdg";
    set.rebuild_index();
    EXPECT_TRUE(make_markers(set).empty());
    std::vector<Marker> none;
    move_marker(none, set, 0, glm::vec3(1.0f));  // out of range: nothing happens
    EXPECT_TRUE(fit_markers(set, Mesh{}, {{"x", "C_missing_wdg", glm::vec3(NAN)}}).empty());
}

}  // namespace
