// Placing templates, live mirroring, the arm fit and attaching parts, checked in numbers.
#include "core/base/input_error.h"
#include "core/fit/fit_arms.h"
#include "core/fit/place_template.h"
#include "core/widgets/add_part.h"
#include "core/widgets/widget_set.h"
#include "support/test_support.h"

#include <cmath>

namespace {

constexpr float kH = 1.8f;

// A character of height 1.8 m standing on y = 0, centred on the mirror plane.
rs::Bounds bounds(float width, float height = kH, float depth = 0.35f) {
    return {glm::vec3(-0.5f * width, 0.0f, -0.5f * depth), glm::vec3(0.5f * width, height, 0.5f * depth)};
}

rs::WidgetSet biped(const rs::Bounds& b) { return rs::place_template(rs::load_template(rs::template_path("biped")), b); }

const glm::vec3& pos(const rs::WidgetSet& s, const std::string& name) {
    const int i = s.find(name);
    EXPECT_GE(i, 0) << name;
    return s.widgets.at(i < 0 ? 0 : i).position;
}

// Every right widget is the exact mirror of its left partner.
void expect_mirrored(const rs::WidgetSet& s) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (s.widgets[i].def.side != rs::Side::Right) continue;
        const int l = s.mirror_of(static_cast<int>(i));
        ASSERT_GE(l, 0) << s.widgets[i].def.name;
        EXPECT_EQ(s.widgets[i].position, rs::mirror_point(s.widgets[l].position)) << s.widgets[i].def.name;
    }
}

}  // namespace

TEST(WidgetSet, PlacesBipedByHeight) {
    const rs::WidgetSet s = biped(bounds(1.9f));  // T-pose wide: no arm fit
    EXPECT_EQ(s.size(), 76u);
    EXPECT_NEAR(pos(s, "C_head_wdg").y, 0.89f * kH, 1e-5f);
    EXPECT_NEAR(pos(s, "C_head_wdg").z, 0.01f * kH, 1e-6f);
    EXPECT_EQ(pos(s, "C_head_wdg").x, 0.0f);
    EXPECT_EQ(pos(s, "C_root_wdg"), glm::vec3(0.0f));
    EXPECT_NEAR(pos(s, "L_knee_wdg").x, 0.06f * kH, 1e-6f);
    EXPECT_NEAR(pos(s, "L_wrist_wdg").x, 0.42f * kH, 1e-6f);
    EXPECT_EQ(pos(s, "L_wrist_wdg").y, pos(s, "L_shoulder_wdg").y);  // still a T
    expect_mirrored(s);
}

TEST(WidgetSet, PlacesFromTheGroundCentre) {
    // Feet at y = 2, depth centred at z = 1: the template origin follows.
    const rs::Bounds b{glm::vec3(-1.0f, 2.0f, 0.8f), glm::vec3(1.0f, 2.0f + kH, 1.2f)};
    const rs::WidgetSet s = biped(b);
    EXPECT_NEAR(pos(s, "C_root_wdg").y, 2.0f, 1e-6f);
    EXPECT_NEAR(pos(s, "C_root_wdg").z, 1.0f, 1e-6f);
    EXPECT_NEAR(pos(s, "C_head_wdg").y, 2.0f + 0.89f * kH, 1e-5f);
}

TEST(WidgetSet, QuadrupedScalesEachAxisByItsMeasure) {
    const rs::Bounds b = bounds(0.3f, 0.6f, 1.0f);  // width 0.3, height 0.6, length 1.0
    const rs::WidgetSet s = rs::place_template(rs::load_template(rs::template_path("quadruped")), b);
    EXPECT_NEAR(pos(s, "L_shoulder_wdg").x, 0.28f * 0.3f, 1e-6f);
    EXPECT_NEAR(pos(s, "L_shoulder_wdg").y, 0.52f * 0.6f, 1e-6f);
    EXPECT_NEAR(pos(s, "L_shoulder_wdg").z, 0.24f * 1.0f, 1e-6f);
    EXPECT_NEAR(pos(s, "C_tailTip_wdg").z, -0.5f, 1e-6f);
    expect_mirrored(s);
}

TEST(WidgetSet, MovingALeftWidgetMirrorsItsPartnerExactly) {
    rs::WidgetSet s = biped(bounds(1.9f));
    const glm::vec3 p(0.512345f, 1.3f, -0.0731f);
    s.move(s.find("L_elbow_wdg"), p);
    EXPECT_EQ(pos(s, "L_elbow_wdg"), p);
    EXPECT_EQ(pos(s, "R_elbow_wdg").x, -p.x);
    EXPECT_EQ(pos(s, "R_elbow_wdg").y, p.y);
    EXPECT_EQ(pos(s, "R_elbow_wdg").z, p.z);
}

TEST(WidgetSet, MovingARightWidgetMovesTheLeftOne) {
    rs::WidgetSet s = biped(bounds(1.9f));
    const glm::vec3 q(-0.7f, 1.41f, 0.033f);
    s.move(s.find("R_wrist_wdg"), q);
    EXPECT_EQ(pos(s, "R_wrist_wdg"), q);
    EXPECT_EQ(pos(s, "L_wrist_wdg"), glm::vec3(0.7f, 1.41f, 0.033f));
}

TEST(WidgetSet, CentreWidgetsStayOnThePlane) {
    rs::WidgetSet s = biped(bounds(1.9f));
    s.move(s.find("C_head_wdg"), glm::vec3(0.3f, 1.61f, 0.02f));
    EXPECT_EQ(pos(s, "C_head_wdg"), glm::vec3(0.0f, 1.61f, 0.02f));
    s.mirror.enabled = false;  // the plane is its own option
    s.move(s.find("C_neck1_wdg"), glm::vec3(-0.1f, 1.5f, 0.0f));
    EXPECT_EQ(pos(s, "C_neck1_wdg").x, 0.0f);
    s.mirror.centre_on_plane = false;
    s.move(s.find("C_head_wdg"), glm::vec3(0.3f, 1.61f, 0.02f));
    EXPECT_EQ(pos(s, "C_head_wdg").x, 0.3f);
}

TEST(WidgetSet, MirroringOffLeavesThePartnerAlone) {
    rs::WidgetSet s = biped(bounds(1.9f));
    s.mirror.enabled = false;
    const glm::vec3 before = pos(s, "R_knee_wdg");
    s.move(s.find("L_knee_wdg"), glm::vec3(0.2f, 0.5f, 0.05f));
    EXPECT_EQ(pos(s, "L_knee_wdg"), glm::vec3(0.2f, 0.5f, 0.05f));
    EXPECT_EQ(pos(s, "R_knee_wdg"), before);
}

TEST(WidgetSet, BadMovesAreIgnored) {
    rs::WidgetSet s = biped(bounds(1.9f));
    const glm::vec3 before = pos(s, "L_knee_wdg");
    s.move(s.find("L_knee_wdg"), glm::vec3(NAN, 0.5f, 0.0f));
    s.move(-1, glm::vec3(0.0f));
    s.move(static_cast<int>(s.size()), glm::vec3(0.0f));
    EXPECT_EQ(pos(s, "L_knee_wdg"), before);
}

TEST(WidgetSet, MirrorNowCopiesLeftOntoRight) {
    rs::WidgetSet s = biped(bounds(1.9f));
    s.mirror.enabled = false;
    // Scatter both sides independently, then mirror once.
    for (size_t i = 0; i < s.size(); ++i) {
        const float k = static_cast<float>(i);
        if (s.widgets[i].def.side != rs::Side::Center)
            s.move(static_cast<int>(i), s.widgets[i].position + glm::vec3(0.01f * std::sin(k), 0.003f * k, -0.002f * k));
    }
    EXPECT_NE(pos(s, "R_elbow_wdg"), rs::mirror_point(pos(s, "L_elbow_wdg")));
    const glm::vec3 left_elbow = pos(s, "L_elbow_wdg");
    s.mirror_now(rs::Side::Left);
    expect_mirrored(s);
    EXPECT_EQ(pos(s, "L_elbow_wdg"), left_elbow);  // the source side is untouched
}

TEST(WidgetSet, MirrorNowFromRight) {
    rs::WidgetSet s = biped(bounds(1.9f));
    s.mirror.enabled = false;
    s.move(s.find("R_ankle_wdg"), glm::vec3(-0.2f, 0.1f, 0.0f));
    s.mirror_now(rs::Side::Right);
    EXPECT_EQ(pos(s, "L_ankle_wdg"), glm::vec3(0.2f, 0.1f, 0.0f));
}

TEST(WidgetSet, ArmFitTurnsTheTIntoTheMeshsA) {
    const rs::WidgetTemplate t = rs::load_template(rs::template_path("biped"));
    const rs::Bounds narrow = bounds(0.8f * kH);  // an A-pose: half-width 0.4 H < 0.52 H reach
    const rs::WidgetSet s = rs::place_template(t, narrow);
    const glm::vec3 shoulder = pos(s, "L_shoulder_wdg"), elbow = pos(s, "L_elbow_wdg"), wrist = pos(s, "L_wrist_wdg");
    EXPECT_LT(wrist.y, shoulder.y - 0.1f);
    EXPECT_LT(elbow.y, shoulder.y);
    // A rigid rotation about the shoulder: the upper arm keeps its template length.
    const glm::vec3 t_shoulder = t.widgets[t.find("L_shoulder_wdg")].relative * kH;
    const glm::vec3 t_elbow = t.widgets[t.find("L_elbow_wdg")].relative * kH;
    const glm::vec3 t_wrist = t.widgets[t.find("L_wrist_wdg")].relative * kH;
    EXPECT_NEAR(glm::length(elbow - shoulder), glm::length(t_elbow - t_shoulder), 1e-5f);
    EXPECT_NEAR(glm::length(wrist - elbow), glm::length(t_wrist - t_elbow), 1e-5f);
    EXPECT_EQ(shoulder, t_shoulder);           // the pivot does not move
    EXPECT_EQ(pos(s, "L_clavicle_wdg").y, 0.81f * kH);  // nor does the clavicle
    // The furthest hand widget lands at 0.97 of the half-width.
    float reach = 0.0f;
    for (const rs::Widget& w : s.widgets)
        if (w.def.module == "L_hand" || w.def.module == "L_arm") reach = std::max(reach, w.position.x);
    EXPECT_NEAR(reach, rs::kArmReachFraction * 0.4f * kH, 1e-4f);
    // The angle: about 46 degrees for this width (cos a ~ (0.388 - 0.10) / 0.42).
    rs::WidgetSet again = rs::place_template(t, bounds(1.9f));
    EXPECT_EQ(rs::fit_arms(again, bounds(1.9f)), 0.0f);
    const float angle = rs::fit_arms(again, narrow);
    EXPECT_GT(angle, 0.70f);
    EXPECT_LT(angle, 0.90f);
    expect_mirrored(s);
}

TEST(WidgetSet, ArmPartUnderTheChestGetsTaggedNamesAndMirroredPartners) {
    rs::WidgetSet s = biped(bounds(1.9f));
    const size_t before = s.size();
    const rs::WidgetTemplate arm = rs::load_template(rs::template_path("arm"));
    rs::add_part(s, arm, "C_chest_wdg", "extra", bounds(1.9f));
    EXPECT_EQ(s.size(), before + 8);
    const int shoulder = s.find("L_extra_shoulder_wdg");
    ASSERT_GE(shoulder, 0);
    EXPECT_EQ(s.widgets[shoulder].def.parent, "L_extra_clavicle_wdg");
    EXPECT_EQ(s.widgets[shoulder].def.module, "L_extra_arm");
    EXPECT_EQ(s.widgets[shoulder].def.side, rs::Side::Left);
    EXPECT_EQ(s.widgets[s.find("L_extra_clavicle_wdg")].def.parent, "C_chest_wdg");
    EXPECT_EQ(s.widgets[s.find("R_extra_clavicle_wdg")].def.parent, "C_chest_wdg");
    EXPECT_EQ(s.widgets[s.find("R_extra_wrist_wdg")].def.parent, "R_extra_elbow_wdg");
    EXPECT_EQ(s.widgets[s.find("R_extra_wrist_wdg")].def.module, "R_extra_arm");
    // Offsets from the chest, in heights: the shoulder is 0.10 H out and 0.08 H up.
    const glm::vec3 chest = pos(s, "C_chest_wdg");
    EXPECT_NEAR(pos(s, "L_extra_shoulder_wdg").x, chest.x + 0.10f * kH, 1e-6f);
    EXPECT_NEAR(pos(s, "L_extra_shoulder_wdg").y, chest.y + 0.08f * kH, 1e-5f);
    for (const char* part : {"clavicle", "shoulder", "elbow", "wrist"}) {
        const std::string l = std::string("L_extra_") + part + "_wdg", r = std::string("R_extra_") + part + "_wdg";
        EXPECT_EQ(pos(s, r), rs::mirror_point(pos(s, l))) << part;
        EXPECT_EQ(s.widgets[s.mirror_of(s.find(l))].def.name, r);
        EXPECT_EQ(s.widgets[s.mirror_of(s.find(r))].def.name, l);
    }
    // The new pair mirrors live like the template's own.
    s.move(s.find("L_extra_elbow_wdg"), glm::vec3(0.5f, 1.4f, 0.1f));
    EXPECT_EQ(pos(s, "R_extra_elbow_wdg"), glm::vec3(-0.5f, 1.4f, 0.1f));
    // Parents still come before children.
    for (size_t i = 0; i < s.size(); ++i)
        if (!s.widgets[i].def.parent.empty()) {
            EXPECT_LT(s.find(s.widgets[i].def.parent), static_cast<int>(i));
        }
}

TEST(WidgetSet, AddingAPartTwiceWithTheSameTagThrows) {
    rs::WidgetSet s = biped(bounds(1.9f));
    const rs::WidgetTemplate arm = rs::load_template(rs::template_path("arm"));
    rs::add_part(s, arm, "C_chest_wdg", "extra", bounds(1.9f));
    const size_t size = s.size();
    EXPECT_THROW(rs::add_part(s, arm, "C_chest_wdg", "extra", bounds(1.9f)), rs::InputError);
    EXPECT_EQ(s.size(), size);  // nothing half-added
    EXPECT_THROW(rs::add_part(s, arm, "C_chest_wdg", "", bounds(1.9f)), rs::InputError);  // L_clavicle_wdg exists
    EXPECT_THROW(rs::add_part(s, arm, "C_chst_wdg", "other", bounds(1.9f)), rs::InputError);
    EXPECT_THROW(rs::add_part(s, arm, "C_chest_wdg", "bad tag", bounds(1.9f)), rs::InputError);
    rs::add_part(s, arm, "C_chest_wdg", "other", bounds(1.9f));
    EXPECT_EQ(s.size(), size + 8);
}

TEST(WidgetSet, MissingParentErrorNamesIt) {
    rs::WidgetSet s = biped(bounds(1.9f));
    try {
        rs::add_part(s, rs::load_template(rs::template_path("arm")), "C_chst_wdg", "x", bounds(1.9f));
        ADD_FAILURE() << "no throw";
    } catch (const rs::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'C_chst_wdg'"), std::string::npos) << e.what();
    }
}

TEST(WidgetSet, HandUnderAWristFollowsTheWristsSide) {
    rs::WidgetSet s = biped(bounds(1.9f));
    rs::add_part(s, rs::load_template(rs::template_path("hand")), "R_wrist_wdg", "six", bounds(1.9f));
    // Attached under the right wrist: right widgets, offsets mirrored, left partners generated.
    const glm::vec3 wrist = pos(s, "R_wrist_wdg");
    const glm::vec3 thumb = pos(s, "R_six_thumb1_wdg");
    EXPECT_NEAR(thumb.x, wrist.x - 0.015f * kH, 1e-5f);
    EXPECT_EQ(s.widgets[s.find("R_six_thumb1_wdg")].def.parent, "R_wrist_wdg");
    EXPECT_EQ(s.widgets[s.find("L_six_thumb1_wdg")].def.parent, "L_wrist_wdg");
    EXPECT_EQ(pos(s, "L_six_thumb1_wdg"), rs::mirror_point(thumb));
    expect_mirrored(s);
}

TEST(WidgetSet, CentrePartTakesASideParentsSide) {
    rs::WidgetSet s = biped(bounds(1.9f));
    rs::add_part(s, rs::load_template(rs::template_path("tail")), "L_wrist_wdg", "whip", bounds(1.9f));
    const int first = s.find("L_whip_tail1_wdg");
    ASSERT_GE(first, 0);
    EXPECT_EQ(s.widgets[first].def.side, rs::Side::Left);
    EXPECT_EQ(s.widgets[first].def.module, "L_whip_tail");
    EXPECT_GE(s.find("R_whip_tailTip_wdg"), 0);
    EXPECT_EQ(s.find("C_whip_tail1_wdg"), -1);
    EXPECT_EQ(pos(s, "L_whip_tail1_wdg").x, pos(s, "L_wrist_wdg").x);  // the tail has no X offset
    expect_mirrored(s);
}

TEST(WidgetSet, CentrePartUnderACentreParentStaysCentre) {
    rs::WidgetSet s = rs::place_template(rs::load_template(rs::template_path("quadruped")), bounds(0.3f, 0.6f, 1.0f));
    const size_t before = s.size();
    rs::add_part(s, rs::load_template(rs::template_path("tail")), "C_head_wdg", "horn", bounds(0.3f, 0.6f, 1.0f));
    EXPECT_EQ(s.size(), before + 6);  // centre only: no partners
    EXPECT_EQ(pos(s, "C_horn_tail1_wdg").x, 0.0f);
    EXPECT_EQ(s.widgets[s.find("C_horn_tail1_wdg")].def.mirror, "");
}

TEST(WidgetSet, LeftPartWithMirroringOffGetsNoPartners) {
    rs::WidgetSet s = biped(bounds(1.9f));
    s.mirror.enabled = false;
    const size_t before = s.size();
    rs::add_part(s, rs::load_template(rs::template_path("leg")), "C_hips_wdg", "third", bounds(1.9f));
    EXPECT_EQ(s.size(), before + 8);
    EXPECT_EQ(s.find("R_third_hip_wdg"), -1);
    EXPECT_TRUE(s.widgets[s.find("L_third_heel_wdg")].def.pivot_only);
}

TEST(WidgetSet, RejectsUnusableInput) {
    const rs::WidgetTemplate t = rs::load_template(rs::template_path("biped"));
    EXPECT_THROW(rs::place_template(t, rs::Bounds{}), rs::InputError);  // an empty mesh
    EXPECT_THROW(rs::place_template(t, rs::Bounds{glm::vec3(0.0f), glm::vec3(1.0f, NAN, 1.0f)}), rs::InputError);
    EXPECT_THROW(rs::place_template(rs::load_template(rs::template_path("arm")), bounds(1.9f)), rs::InputError);
    rs::WidgetSet s = biped(bounds(1.9f));
    EXPECT_THROW(rs::add_part(s, t, "C_chest_wdg", "x", bounds(1.9f)), rs::InputError);  // not a part
}

TEST(WidgetSet, FindSurvivesDirectEdits) {
    rs::WidgetSet s = biped(bounds(1.9f));
    s.widgets.erase(s.widgets.begin() + 1);  // no rebuild_index()
    EXPECT_EQ(s.find("C_hips_wdg"), -1);
    EXPECT_EQ(s.widgets[s.find("C_head_wdg")].def.name, "C_head_wdg");
}
