// The fit's contract: exact mirror images, confidences in range, locked widgets kept, the
// bounds placement (with a note) on meshes without legs, and Fit chain's proportions.
#include "core/base/json_util.h"
#include "core/fit/auto_fit.h"
#include "core/fit/fit_report_json.h"
#include "core/fit/place_template.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <cmath>

namespace {

using namespace rs;

const char* const kSkinned[] = {"Fox", "Quaternius_Wolf", "Quaternius_ShibaInu", "CesiumMan", "RiggedFigure",
                                "Quaternius_ModularMen_Casual", "Quaternius_Bull", "Quaternius_Husky", "Quaternius_Donkey",
                                "Quaternius_Stegosaurus", "Quaternius_Rat", "Quaternius_Trex", "Quaternius_George",
                                "Quaternius_platformer_game_Character"};

// A UV sphere of radius 1 centred at (0, 1, 0): no feet, nothing to fit.
Mesh sphere() {
    Mesh m;
    const int rings = 16, segments = 32;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const float th = 3.14159265f * r / rings, ph = 2.0f * 3.14159265f * s / segments;
            m.positions.push_back({std::sin(th) * std::cos(ph), 1.0f + std::cos(th), std::sin(th) * std::sin(ph)});
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = r * segments + s, b = r * segments + (s + 1) % segments, c = a + segments, d = b + segments;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    return m;
}

void expect_bounds_placement(const Mesh& mesh, const std::string& why) {
    const Bounds bounds = compute_bounds(mesh);
    const WidgetTemplate t = load_template(template_path("biped"));
    FitReport report;
    const WidgetSet set = place_and_fit(t, mesh, bounds, true, report);
    const WidgetSet want = place_template(t, bounds);
    EXPECT_FALSE(report.fitted) << why;
    ASSERT_FALSE(report.notes.empty()) << why;
    EXPECT_NE(report.notes.back().find("fit skipped"), std::string::npos) << report.notes.back();
    ASSERT_EQ(set.size(), want.size());
    for (size_t i = 0; i < set.size(); ++i) EXPECT_EQ(set.widgets[i].position, want.widgets[i].position) << set.widgets[i].def.name;
}

TEST(Fit, SphereKeepsTheBoundsPlacementWithANote) { expect_bounds_placement(sphere(), "sphere"); }

TEST(Fit, OneTriangleKeepsTheBoundsPlacementWithANote) {
    Mesh m;
    m.positions = {{-0.5f, 0.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.1f}};
    m.indices = {0, 1, 2};
    expect_bounds_placement(m, "one triangle");
}

TEST(Fit, NoFitOptionGivesTheBoundsPlacement) {
    RS_REQUIRE_SHARED_ASSET(glb, "CesiumMan.glb");
    OpenOptions off;
    off.fit = false;
    const Scene scene = open_scene(glb, off);
    const WidgetSet want = place_template(load_template(template_path("biped")), scene.bounds);
    EXPECT_FALSE(scene.fit.fitted);
    ASSERT_EQ(scene.fit.notes.size(), 1u);
    EXPECT_NE(scene.fit.notes[0].find("--no-fit"), std::string::npos);
    ASSERT_EQ(scene.project.widgets.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(scene.project.widgets.widgets[i].position, want.widgets[i].position);
}

TEST(Fit, LeftAndRightAreExactMirrorImagesAndConfidencesInRange) {
    for (const char* name : kSkinned) {
        RS_REQUIRE_SHARED_ASSET(glb, std::string(name) + ".glb");
        const Scene scene = open_scene(glb);
        EXPECT_TRUE(scene.fit.fitted) << name;
        const WidgetSet& w = scene.project.widgets;
        for (size_t i = 0; i < w.size(); ++i) {
            const glm::vec3& p = w.widgets[i].position;
            EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << name << " " << w.widgets[i].def.name;
            if (w.widgets[i].def.side == Side::Center) { EXPECT_EQ(p.x, 0.0f) << name << " " << w.widgets[i].def.name; }
            const int m = w.mirror_of(static_cast<int>(i));
            if (m >= 0) { EXPECT_EQ(p, mirror_point(w.widgets[m].position)) << name << " " << w.widgets[i].def.name; }
            const auto c = scene.fit.confidence.find(w.widgets[i].def.name);
            ASSERT_NE(c, scene.fit.confidence.end()) << name << " " << w.widgets[i].def.name;
            EXPECT_GT(c->second, 0.0f);
            EXPECT_LE(c->second, 1.0f);
        }
        // The report lists the least sure first.
        const auto order = least_confident(scene.fit);
        for (size_t i = 1; i < order.size(); ++i) EXPECT_LE(order[i - 1].second, order[i].second);
    }
}

TEST(Fit, LockedWidgetsStayWhereTheUserPutThem) {
    RS_REQUIRE_SHARED_ASSET(glb, "CesiumMan.glb");
    OpenOptions off;
    off.fit = false;
    const Scene scene = open_scene(glb, off);
    const WidgetSet placed = scene.project.widgets;
    WidgetSet free = placed, locked = placed;
    const glm::vec3 moved(0.3f, 1.0f, 0.05f);
    locked.move(locked.find("L_elbow_wdg"), moved);  // also moves R_elbow_wdg to the mirror image
    const FitReport a = fit_widgets(free, placed, scene.mesh);
    const FitReport b = fit_widgets(locked, placed, scene.mesh, {"L_elbow_wdg", "R_elbow_wdg"});
    ASSERT_TRUE(a.fitted && b.fitted);
    EXPECT_EQ(locked.widgets[locked.find("L_elbow_wdg")].position, moved);
    EXPECT_EQ(locked.widgets[locked.find("R_elbow_wdg")].position, mirror_point(moved));
    EXPECT_EQ(b.confidence.count("L_elbow_wdg"), 0u);
    // Everything else lands where the free fit puts it, away from the bounds placement.
    for (const char* n : {"L_wrist_wdg", "L_knee_wdg", "C_head_wdg"}) {
        EXPECT_EQ(locked.widgets[locked.find(n)].position, free.widgets[free.find(n)].position) << n;
        EXPECT_GT(glm::length(free.widgets[free.find(n)].position - placed.widgets[placed.find(n)].position), 0.01f) << n;
    }
}

TEST(Fit, FitChainKeepsTheTemplateProportionsFromTheMovedEnd) {
    RS_REQUIRE_SHARED_ASSET(glb, "CesiumMan.glb");
    const Scene scene = open_scene(glb);
    const WidgetSet placed = place_template(load_template(template_path("biped")), scene.bounds);
    WidgetSet set = scene.project.widgets;
    const int wrist = set.find("L_wrist_wdg");
    const glm::vec3 end = set.widgets[wrist].position + glm::vec3(-0.05f, -0.2f, 0.1f);
    set.move(wrist, end);
    const std::vector<std::string> moved = refit_chain(set, placed, "L_wrist_wdg");
    EXPECT_EQ(moved, (std::vector<std::string>{"L_shoulder_wdg", "R_shoulder_wdg", "L_elbow_wdg", "R_elbow_wdg"}));
    const auto at = [&](const WidgetSet& w, const char* n) { return w.widgets[w.find(n)].position; };
    EXPECT_EQ(at(set, "L_wrist_wdg"), end);
    EXPECT_EQ(at(set, "L_clavicle_wdg"), at(scene.project.widgets, "L_clavicle_wdg"));  // the chain's root stays
    // The bone lengths keep the template's ratios along the chain.
    const auto ratio = [&](const WidgetSet& w) {
        return glm::length(at(w, "L_elbow_wdg") - at(w, "L_shoulder_wdg")) / glm::length(at(w, "L_wrist_wdg") - at(w, "L_elbow_wdg"));
    };
    EXPECT_NEAR(ratio(set), ratio(placed), 1e-4f);
    EXPECT_EQ(at(set, "R_elbow_wdg"), mirror_point(at(set, "L_elbow_wdg")));
    EXPECT_TRUE(refit_chain(set, placed, "C_root_wdg").empty());  // no chain above the root
}

}  // namespace

namespace {

// The artist joint `name` of a shared character (NAME.joints.json).
glm::vec3 artist_joint(const std::string& character, const std::string& name) {
    const std::string file = test::shared_asset(character + ".joints.json");
    const json all = parse_json(test::read_file(file), file);
    for (const json& j : all.at("joints"))
        if (j.at("name").get<std::string>() == name) return {j.at("position")[0].get<float>(), j.at("position")[1].get<float>(), j.at("position")[2].get<float>()};
    ADD_FAILURE() << name << " not in " << file;
    return glm::vec3(0.0f);
}

}  // namespace

// The chibi platformer character's long ears get an ear chain a side along them; the head chain
// stays in the skull below them; the other characters of the table get none (but George, whose
// antennae are followed the same way).
TEST(Fit, LongEarsGetAnEarChainAndTheHeadStaysInTheSkull) {
    RS_REQUIRE_SHARED_ASSET(glb, "Quaternius_platformer_game_Character.glb");
    const Scene scene = open_scene(glb);
    const WidgetSet& w = scene.project.widgets;
    const float h = scene.bounds.size().y;
    const auto at = [&](const char* n) {
        EXPECT_GE(w.find(n), 0) << n;
        return w.find(n) >= 0 ? w.widgets[w.find(n)].position : glm::vec3(0.0f);
    };
    EXPECT_EQ(w.widgets[w.find("L_ear1_wdg")].def.parent, "C_head_wdg");
    EXPECT_EQ(at("R_ear3_wdg"), mirror_point(at("L_ear3_wdg")));
    EXPECT_NEAR(at("L_earTip_wdg").y, scene.bounds.max.y, 0.01f * h);  // the ear's tip is the mesh's top
    for (const char* n : {"Ear2.L", "Ear3.L"}) {
        float nearest = 1e9f;
        for (const char* e : {"L_ear1_wdg", "L_ear2_wdg", "L_ear3_wdg", "L_earTip_wdg"}) nearest = std::min(nearest, glm::length(at(e) - artist_joint("Quaternius_platformer_game_Character", n)));
        EXPECT_LT(nearest, 0.03f * h) << n;
    }
    EXPECT_LT(at("C_headEnd_wdg").y, at("L_ear3_wdg").y);  // the head chain ends at the skull, under the ears
    EXPECT_NEAR(glm::length(at("C_head_wdg") - artist_joint("Quaternius_platformer_game_Character", "Head")), 0.0f, 0.02f * h);
    for (const char* name : {"CesiumMan", "Quaternius_ModularMen_Casual", "Quaternius_Trex"}) {
        RS_REQUIRE_SHARED_ASSET(other, std::string(name) + ".glb");
        EXPECT_LT(open_scene(other).project.widgets.find("L_ear1_wdg"), 0) << name;
    }
}

// The T-rex: a biped with a tail, its spine along the horizontal body and its small arms found.
TEST(Fit, TrexSpineFollowsItsHorizontalBodyAndItsSmallArmsAreFound) {
    RS_REQUIRE_SHARED_ASSET(glb, "Quaternius_Trex.glb");
    const Scene scene = open_scene(glb);
    const WidgetSet& w = scene.project.widgets;
    const float diag = glm::length(scene.bounds.size());
    const auto at = [&](const char* n) { return w.widgets[w.find(n)].position; };
    // Each artist joint has a widget of its part near it (fractions of the diagonal).
    const auto near_artist = [&](std::vector<const char*> widgets, const char* joint, float within) {
        float nearest = 1e9f;
        for (const char* wdg : widgets) nearest = std::min(nearest, glm::length(at(wdg) - artist_joint("Quaternius_Trex", joint)));
        EXPECT_LT(nearest, within * diag) << joint;
    };
    ASSERT_GE(w.find("C_tail1_wdg"), 0);
    EXPECT_GT(at("C_chest_wdg").z - at("C_hips_wdg").z, 2.0f * std::abs(at("C_chest_wdg").y - at("C_hips_wdg").y));
    const std::vector<const char*> spine = {"C_hips_wdg", "C_spine1_wdg", "C_spine2_wdg", "C_spine3_wdg", "C_chest_wdg",
                                            "C_neck1_wdg", "C_neck2_wdg", "C_head_wdg"};
    for (const char* joint : {"Back", "Torso", "Neck", "Head"}) near_artist(spine, joint, 0.025f);
    const std::vector<const char*> arm = {"L_clavicle_wdg", "L_shoulder_wdg", "L_elbow_wdg", "L_wrist_wdg"};
    for (const char* joint : {"FrontUpLeg.L", "FrontLowLeg.L", "FrontFoot.L"}) near_artist(arm, joint, 0.03f);
    near_artist({"L_hip_wdg"}, "BackUpLeg.L", 0.02f);
    for (const std::string& n : scene.fit.notes) EXPECT_EQ(n.find("arms not found"), std::string::npos) << n;
}
