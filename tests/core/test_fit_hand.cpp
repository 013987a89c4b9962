// The fingers fitted from the mesh: five boxes on a palm (the chains follow the boxes), a
// mitten (the chains spread inside it), the makehuman body against its reference finger bones,
// and no finger widget outside the mesh on any shared character.
#include "core/base/json_util.h"
#include "core/fit/auto_fit.h"
#include "core/fit/fit_hand.h"
#include "core/fit/place_template.h"
#include "core/geom/inside_mesh.h"
#include "core/project/scene.h"
#include "core/widgets/widget_template.h"
#include "support/test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace {

using namespace rs;

const char* const kFingers[5] = {"thumb", "index", "middle", "ring", "pinky"};
const char* const kJoints[4] = {"1", "2", "3", "Tip"};

std::string widget(const char* side, const char* finger, const char* joint) {
    return std::string(side) + finger + joint + "_wdg";
}

void add_box(Mesh& m, glm::vec3 lo, glm::vec3 hi) {
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) m.indices.insert(m.indices.end(), {b + f[0], b + f[1], b + f[2], b + f[0], b + f[2], b + f[3]});
}

// A left arm along +X in boxes: the forearm from the elbow (x 0) to the wrist (x 1), a palm
// to x 1.8 (z -0.4..0.4), and a thumb leaving its front edge at x 1.5 (z 0.42..0.56, to x 2).
// With `fingers`, four boxes beyond the palm; without, the palm is a mitten to x 2.5.
Mesh box_hand(bool fingers) {
    Mesh m;
    add_box(m, {0.0f, -0.1f, -0.1f}, {1.0f, 0.1f, 0.1f});
    add_box(m, {1.0f, -0.08f, -0.4f}, {fingers ? 1.8f : 2.5f, 0.08f, 0.4f});
    add_box(m, {1.2f, -0.06f, 0.3f}, {1.5f, 0.06f, 0.5f});    // the thumb's root, inside the palm's edge
    add_box(m, {1.45f, -0.06f, 0.42f}, {2.0f, 0.06f, 0.56f});  // the thumb
    if (fingers) {
        add_box(m, {1.75f, -0.06f, 0.22f}, {2.6f, 0.06f, 0.34f});    // index
        add_box(m, {1.75f, -0.06f, 0.06f}, {2.7f, 0.06f, 0.18f});    // middle
        add_box(m, {1.75f, -0.06f, -0.10f}, {2.6f, 0.06f, 0.02f});   // ring
        add_box(m, {1.75f, -0.06f, -0.26f}, {2.4f, 0.06f, -0.14f});  // pinky
    }
    return m;
}

struct Fitted {
    WidgetSet set;
    HandFit hand;
};

// The biped template with its left elbow and wrist on the box arm, the hand carried onto the
// arm as fit_biped does, then fit_hand.
Fitted fit_box_hand(const Mesh& m) {
    const MeshSlicer s(m);
    Bounds b;
    b.min = {-3.0f, -3.0f, -1.0f};
    b.max = {3.0f, 3.0f, 1.0f};
    Fitted out{place_template(load_template(template_path("biped")), b), {}};
    FitReport report;
    FitTarget t{out.set, out.set, nullptr, report, {}};
    t.put("L_elbow_wdg", {0.0f, 0.0f, 0.0f}, kConfidenceMeasured);
    t.put("L_wrist_wdg", {1.0f, 0.0f, 0.0f}, kConfidenceMeasured);
    carry_subtree(t, "L_wrist_wdg", "L_wrist_wdg", "L_middleTip_wdg", {1.0f, 0.0f, 0.0f}, {2.7f, 0.0f, 0.0f}, kConfidenceDerived);
    out.hand = fit_hand(t, s, 0.004f * s.diagonal());
    for (const char* f : kFingers)
        for (const char* j : kJoints) {
            const bool thumb = f == kFingers[0];
            const float want = thumb ? (out.hand.thumb ? 0.9f : 0.6f) : (out.hand.mitten ? 0.3f : 0.9f);  // 0.6: carried
            EXPECT_EQ(report.confidence.at(widget("L_", f, j)), want) << f << j;
        }
    return out;
}

glm::vec3 at(const WidgetSet& s, const std::string& name) { return s.widgets[s.find(name)].position; }

void expect_mirrored(const WidgetSet& s) {
    for (const char* f : kFingers)
        for (const char* j : kJoints) EXPECT_EQ(at(s, widget("R_", f, j)), mirror_point(at(s, widget("L_", f, j)))) << f << j;
}

TEST(FitHand, ChainsFollowFiveBoxFingers) {
    const Fitted f = fit_box_hand(box_hand(true));
    ASSERT_TRUE(f.hand.found);
    EXPECT_FALSE(f.hand.mitten);
    EXPECT_TRUE(f.hand.thumb);
    EXPECT_EQ(f.hand.fingers, 4);
    const float step = 1.7f / kHandSections;  // the template hand as carried: wrist to x 2.7
    // Each finger's widgets on its box's centre line (y 0, z), spaced along it; the knuckle in
    // the palm (before x 1.8, where the finger leaves it), the tip at the box's end. The hand's
    // frame leans towards the thumb (its vertices' mean), so the sections cross the boxes
    // slightly obliquely: the tip within a step and a half of the end.
    const float centre_z[4] = {0.28f, 0.12f, -0.04f, -0.20f}, end_x[4] = {2.6f, 2.7f, 2.6f, 2.4f};
    for (int k = 0; k < 4; ++k) {
        const char* name = kFingers[k + 1];
        float last_x = 1.0f;
        for (const char* j : kJoints) {
            const glm::vec3 p = at(f.set, widget("L_", name, j));
            EXPECT_NEAR(p.y, 0.0f, 0.01f) << name << j;
            // The knuckle is the line extended back into the palm from the finger's oblique first
            // sections: within a third of the gap between fingers.
            EXPECT_NEAR(p.z, centre_z[k], j == kJoints[0] ? 0.06f : 0.02f) << name << j;
            EXPECT_GT(p.x, last_x + 0.1f) << name << j;
            last_x = p.x;
        }
        const float knuckle = at(f.set, widget("L_", name, "1")).x;
        EXPECT_GT(knuckle, 1.5f) << name;
        EXPECT_LT(knuckle, 1.8f + step) << name;
        EXPECT_NEAR(at(f.set, widget("L_", name, "Tip")).x, end_x[k], 1.5f * step) << name;
    }
    // The thumb along its box, its first joint halfway from the wrist to where it leaves the
    // palm (x 1.5), its second at the template's fraction between the two.
    for (const char* j : {"3", "Tip"}) EXPECT_NEAR(at(f.set, widget("L_", "thumb", j)).z, 0.49f, 0.02f) << j;
    EXPECT_NEAR(at(f.set, "L_thumbTip_wdg").x, 2.0f, 1.5f * step);
    const glm::vec3 root = at(f.set, "L_thumb1_wdg");
    EXPECT_NEAR(root.x, 1.25f, 2.0f * step);
    EXPECT_NEAR(root.z, 0.245f, 0.5f * step);
    EXPECT_GT(at(f.set, "L_thumb2_wdg").z, root.z + 0.1f);
    expect_mirrored(f.set);
}

TEST(FitHand, ChainsSpreadInsideAMitten) {
    const Mesh m = box_hand(false);
    const Fitted f = fit_box_hand(m);
    ASSERT_TRUE(f.hand.found);
    EXPECT_TRUE(f.hand.mitten);
    EXPECT_TRUE(f.hand.thumb);
    EXPECT_EQ(f.hand.fingers, 0);
    EXPECT_NEAR(f.hand.length, 1.5f, 1.7f / kHandSections);  // wrist to the mitten's end and the thumb's
    // Evenly across the mitten's width (0.8): z 0.3, 0.1, -0.1, -0.3, the index at the front.
    const InsideMesh inside(m);
    for (int k = 0; k < 4; ++k)
        for (const char* j : kJoints) {
            const glm::vec3 p = at(f.set, widget("L_", kFingers[k + 1], j));
            // The tips in the last section, which cuts the box's end obliquely: only in order.
            if (j != kJoints[3]) {
                EXPECT_NEAR(p.z, 0.3f - 0.2f * static_cast<float>(k), 0.02f) << kFingers[k + 1] << j;
            }
            if (k > 0) {
                EXPECT_LT(p.z, at(f.set, widget("L_", kFingers[k], j)).z) << kFingers[k + 1] << j;
            }
            EXPECT_LE(std::abs(p.y), kSpreadInset * 0.16f + 0.01f);  // the template's curl, within the thickness
            EXPECT_GT(p.x, 1.0f);
            EXPECT_LT(p.x, 2.5f);
            EXPECT_TRUE(inside.inside(p)) << kFingers[k + 1] << j;
        }
    // Each chain keeps a curl (first to last bone) above the guide checks' 3 degrees of "straight".
    for (int k = 1; k < 5; ++k) {
        const glm::vec3 a = at(f.set, widget("L_", kFingers[k], "1")), b = at(f.set, widget("L_", kFingers[k], "2"));
        const glm::vec3 c = at(f.set, widget("L_", kFingers[k], "3")), d = at(f.set, widget("L_", kFingers[k], "Tip"));
        const float curl = std::acos(std::clamp(glm::dot(glm::normalize(b - a), glm::normalize(d - c)), -1.0f, 1.0f));
        EXPECT_GT(curl, glm::radians(3.0f)) << kFingers[k];
    }
    expect_mirrored(f.set);
}

TEST(FitHand, AThumbTheMeshDoesNotSeparateKeepsItsCarriedPlace) {
    Mesh m;
    add_box(m, {0.0f, -0.1f, -0.1f}, {1.0f, 0.1f, 0.1f});
    add_box(m, {1.0f, -0.08f, -0.4f}, {2.5f, 0.08f, 0.4f});
    const Fitted f = fit_box_hand(m);
    ASSERT_TRUE(f.hand.found);
    EXPECT_TRUE(f.hand.mitten);
    EXPECT_FALSE(f.hand.thumb);
    // On the index's side of the mitten's middle, as the template has it (confidence checked
    // in fit_box_hand: not measured).
    for (const char* j : kJoints) EXPECT_GT(at(f.set, widget("L_", "thumb", j)).z, 0.1f) << j;
}

// RigStudio's finger widgets and the makehuman reference bones they stand for: NAME1..3 at
// the heads of fingerN-1..3, the tip at fingerN-3's tail (N = 1 for the thumb .. 5 the pinky).
double makehuman_finger_error(const Scene& scene, const json& bones) {
    std::map<std::string, const json*> by_name;
    for (const json& b : bones.at("joints")) by_name[b.at("name").get<std::string>()] = &b;
    const auto vec = [](const json& v) { return glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>()); };
    double sum = 0.0;
    int n = 0;
    for (const char* side : {"L", "R"})
        for (int f = 0; f < 5; ++f)
            for (int j = 0; j < 4; ++j) {
                const std::string bone = "finger" + std::to_string(f + 1) + "-" + std::to_string(std::min(j, 2) + 1) + "." + side;
                const json& b = *by_name.at(bone);
                const glm::vec3 ref = j < 3 ? vec(b.at("position")) : vec(b.at("tail"));
                const WidgetSet& w = scene.project.widgets;
                const float d = glm::length(at(w, widget((std::string(side) + "_").c_str(), kFingers[f], kJoints[j])) - ref);
                if (std::getenv("RS_FIT_VERBOSE"))
                    std::printf("    %s %-6s %-3s %6.3f  at %7.3f %7.3f %7.3f  ref %7.3f %7.3f %7.3f\n", side, kFingers[f], kJoints[j], d,
                                at(w, widget((std::string(side) + "_").c_str(), kFingers[f], kJoints[j])).x,
                                at(w, widget((std::string(side) + "_").c_str(), kFingers[f], kJoints[j])).y,
                                at(w, widget((std::string(side) + "_").c_str(), kFingers[f], kJoints[j])).z, ref.x, ref.y, ref.z);
                sum += d;
                ++n;
            }
    return sum / n / glm::length(scene.bounds.size());
}

TEST(FitHand, MakehumanFingersNearTheReferenceBones) {
    RS_REQUIRE_SHARED_ASSET(obj, "makehuman_body.obj");
    const std::string ref = test::shared_asset("makehuman_body.joints.json");
    const json bones = parse_json(test::read_file(ref), ref);
    const Scene fitted = open_scene(obj);
    const double error = makehuman_finger_error(fitted, bones);
    std::printf("makehuman finger joints: %.2f%% of the diagonal from the reference\n", 100.0 * error);
    // 1.41% with the template's hand carried onto the arm (before the fingers were fitted).
    EXPECT_LT(error, 0.0035);
}

TEST(FitHand, NoFingerWidgetOutsideTheMeshOnSharedCharacters) {
    const auto characters = test::shared_characters();
    if (characters.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    int mittens = 0;
    for (const test::SharedCharacter& c : characters) {
        const Scene scene = test::open_character(c);
        if (scene.project.widgets.find("L_index1_wdg") < 0 || !scene.fit.fitted) continue;
        const InsideMesh inside(scene.mesh);
        const float tolerance = kOutsideTolerance * scene.bounds.size().y;
        for (const char* side : {"L_", "R_"})
            for (const char* f : kFingers)
                for (const char* j : kJoints) {
                    const std::string name = widget(side, f, j);
                    EXPECT_FALSE(inside.outside_by_more_than(at(scene.project.widgets, name), tolerance)) << c.name << " " << name;
                }
        for (const std::string& note : scene.fit.notes) mittens += note.find("no separate fingers") != std::string::npos;
        std::printf("%-40s index2 %.2f thumb2 %.2f\n", c.name.c_str(), scene.fit.confidence.at("L_index2_wdg"), scene.fit.confidence.at("L_thumb2_wdg"));
    }
    EXPECT_GE(mittens, 3);  // CesiumMan, RiggedFigure, the T-rex
}

}  // namespace
