// The auto-fit score on the 14 skinned shared characters, measured as a user meets them: the
// mesh opened with open_scene (which fits the template), the rig built from the placed widgets,
// then for every artist joint marked deforming in NAME.joints.json the distance to the nearest
// joint of the built skeleton, averaged, as a fraction of the mesh's bounding-box diagonal.
//
// The expected scores are the measured ones (see README "Auto-fit") with a margin of 0.3% of the
// diagonal: a change that makes any character noticeably worse fails here.
#include "core/base/json_util.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/test_support.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace {

struct Character {
    const char* name;
    const char* kind;  // the template that must be picked
    float score;       // the measured score (fraction of the diagonal) with the fit
};

// Kinds from ../shared/assets/README.md (a T-rex is a biped with a tail).
const Character kCharacters[] = {
    {"Fox", "quadruped", 0.0f},
    {"Quaternius_Wolf", "quadruped", 0.0f},
    {"Quaternius_ShibaInu", "quadruped", 0.0f},
    {"CesiumMan", "biped", 0.0f},
    {"RiggedFigure", "biped", 0.0f},
    {"Quaternius_ModularMen_Casual", "biped", 0.0f},
    {"Quaternius_Bull", "quadruped", 0.0f},
    {"Quaternius_Husky", "quadruped", 0.0f},
    {"Quaternius_Donkey", "quadruped", 0.0f},
    {"Quaternius_Stegosaurus", "quadruped", 0.0f},
    {"Quaternius_Rat", "quadruped", 0.0f},
    {"Quaternius_Trex", "biped", 0.0f},
    {"Quaternius_George", "biped", 0.0f},
    {"Quaternius_platformer_game_Character", "biped", 0.0f},
};
constexpr float kMargin = 0.003f;

struct Measured {
    std::string template_name;
    float score = 0.0f;
    int outside = 0;  // outside_mesh guide checks
    bool has_tail = false;
};

Measured measure(const std::string& glb, const std::string& joints_file, const rs::OpenOptions& options) {
    const rs::Scene scene = rs::open_scene(glb, options);
    const rs::RigBuildOutput out = rs::build_scene_rig(scene);
    const rs::json joints = rs::parse_json(rs::test::read_file(joints_file), joints_file);
    const float diagonal = glm::length(scene.bounds.size());
    double sum = 0.0;
    int count = 0;
    for (const rs::json& j : joints.at("joints")) {
        if (!j.value("deforming", true)) continue;
        const glm::vec3 p(j.at("position")[0].get<float>(), j.at("position")[1].get<float>(), j.at("position")[2].get<float>());
        float best = std::numeric_limits<float>::max();
        for (const rs::Joint& k : out.result.rig.skeleton.joints) best = std::min(best, glm::length(k.position() - p));
        if (std::getenv("RS_FIT_VERBOSE") && best > 0.04f * diagonal)
            std::printf("    far: %-20s %5.2f%%\n", j.at("name").get<std::string>().c_str(), 100.0f * best / diagonal);
        sum += best;
        ++count;
    }
    Measured m;
    m.template_name = scene.project.template_name;
    m.score = count ? static_cast<float>(sum / count) / diagonal : 0.0f;
    for (const rs::GuideIssue& g : out.checks) m.outside += g.kind == "outside_mesh";
    m.has_tail = scene.project.widgets.find("C_tail1_wdg") >= 0;
    if (std::getenv("RS_FIT_VERBOSE"))
        for (const rs::Widget& w : scene.project.widgets.widgets)
            if (w.def.side != rs::Side::Right)
                std::printf("    wdg %-18s %8.3f %8.3f %8.3f\n", w.def.name.c_str(), w.position.x, w.position.y, w.position.z);
    for (const std::string& n : scene.fit.notes) std::printf("    note: %s\n", n.c_str());
    return m;
}

void score_table(const rs::OpenOptions& options, bool assert_scores) {
    double total = 0.0;
    float worst = 0.0f;
    int outside = 0, n = 0;
    for (const Character& c : kCharacters) {
        RS_REQUIRE_SHARED_ASSET(glb, std::string(c.name) + ".glb");
        const Measured m = measure(glb, rs::test::shared_asset(std::string(c.name) + ".joints.json"), options);
        std::printf("%-38s %-10s %5.2f%%  outside %2d%s\n", c.name, m.template_name.c_str(), 100.0f * m.score, m.outside,
                    m.has_tail ? "  tail" : "");
        total += m.score;
        worst = std::max(worst, m.score);
        outside += m.outside;
        ++n;
        if (!assert_scores) continue;
        EXPECT_EQ(m.template_name, c.kind) << c.name;
        EXPECT_LE(m.score, c.score + kMargin) << c.name;
        EXPECT_EQ(m.outside, 0) << c.name;
    }
    std::printf("average %.2f%%, worst %.2f%%, %d joints outside\n", 100.0 * total / n, 100.0f * worst, outside);
}

TEST(FitScore, SharedCharacters) { score_table({}, true); }

}  // namespace
