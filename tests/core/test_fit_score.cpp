// The auto-fit score on the 14 skinned shared characters, measured as a user meets them: the
// mesh opened with open_scene (which fits the template), the rig built from the placed widgets,
// then for every artist joint marked deforming in NAME.joints.json the distance to the nearest
// joint of the built skeleton, averaged, as a fraction of the mesh's bounding-box diagonal.
//
// The expected scores are the measured ones (see README "Auto-fit") with a margin of 0.1% of the
// diagonal: a change that makes any character noticeably worse fails here. The average and the
// worst must also meet the issue's targets (2.5% and 4%).
#include "core/base/json_util.h"
#include "core/fit/auto_fit.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/test_support.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>

namespace {

struct Character {
    const char* name;
    const char* kind;  // the template that must be picked
    float score;       // the measured score (fraction of the diagonal) with the fit
};

// Kinds from ../shared/assets/README.md (a T-rex is a biped with a tail).
const Character kCharacters[] = {
    {"Fox", "quadruped", 0.0209f},
    {"Quaternius_Wolf", "quadruped", 0.0214f},
    {"Quaternius_ShibaInu", "quadruped", 0.0245f},
    {"CesiumMan", "biped", 0.0127f},
    {"RiggedFigure", "biped", 0.0115f},
    {"Quaternius_ModularMen_Casual", "biped", 0.0108f},
    {"Quaternius_Bull", "quadruped", 0.0307f},
    {"Quaternius_Husky", "quadruped", 0.0229f},
    {"Quaternius_Donkey", "quadruped", 0.0212f},
    {"Quaternius_Stegosaurus", "quadruped", 0.0312f},
    {"Quaternius_Rat", "quadruped", 0.0286f},
    {"Quaternius_Trex", "biped", 0.0253f},
    {"Quaternius_George", "biped", 0.0213f},
    {"Quaternius_platformer_game_Character", "biped", 0.0244f},
};
constexpr float kMargin = 0.001f;
// The issue's targets (#11): average and worst character.
constexpr double kTargetAverage = 0.025;
constexpr float kTargetWorst = 0.04f;

struct Measured {
    std::string template_name;
    float score = 0.0f;
    int outside = 0;  // outside_mesh guide checks
    bool has_tail = false;
    float nearest_midline = 1.0f;  // the smallest x of a left joint widget, over the diagonal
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
    for (const rs::Widget& w : scene.project.widgets.widgets)
        if (w.def.side == rs::Side::Left && !w.def.pivot_only) m.nearest_midline = std::min(m.nearest_midline, w.position.x / diagonal);
    if (std::getenv("RS_FIT_VERBOSE"))
        for (const rs::Widget& w : scene.project.widgets.widgets)
            if (w.def.side != rs::Side::Right)
                std::printf("    wdg %-18s %8.3f %8.3f %8.3f\n", w.def.name.c_str(), w.position.x, w.position.y, w.position.z);
    for (const std::string& n : scene.fit.notes) std::printf("    note: %s\n", n.c_str());
    return m;
}

// Prints the table; returns the average score (0 when ../shared is absent) and the worst in `worst_out`.
double score_table(const rs::OpenOptions& options, bool assert_scores, float* worst_out = nullptr) {
    double total = 0.0;
    float worst = 0.0f;
    int outside = 0, n = 0;
    for (const Character& c : kCharacters) {
        const std::string glb = rs::test::shared_asset(std::string(c.name) + ".glb");
        if (glb.empty()) return 0.0;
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
        // No left joint on the mirror plane, where it would meet its right twin (an ear tip or a
        // scapula pulled into the body's centre did; the nearest today is a clavicle, 0.9%).
        EXPECT_GT(m.nearest_midline, 0.005f) << c.name;
    }
    std::printf("average %.2f%%, worst %.2f%%, %d joints outside\n", 100.0 * total / n, 100.0f * worst, outside);
    if (worst_out) *worst_out = worst;
    return total / n;
}

TEST(FitScore, SharedCharacters) {
    if (rs::test::shared_asset("Fox.glb").empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    float worst = 1.0f;
    const double average = score_table({}, true, &worst);
    EXPECT_LE(average, 0.0220 + 0.001);
    EXPECT_LE(average, kTargetAverage);
    EXPECT_LE(worst, kTargetWorst);
}

// The bounds placement (--no-fit), as it was before the fit: the issue's 5.8% average, with
// the template guessed from the bounds (the T-rex gets the quadruped).
TEST(FitScore, BoundsPlacementBefore) {
    if (rs::test::shared_asset("Fox.glb").empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    rs::OpenOptions off;
    off.fit = false;
    EXPECT_NEAR(score_table(off, false), 0.0575, 0.0005);
}

// --- Leave-one-out -------------------------------------------------------------------------
// Each tuned constant of FitParams is varied over a grid, the others at their defaults; for
// each character held out, every constant takes the grid value with the best mean score on the
// other 13, and the held-out character is scored with those values. The defaults must be the
// values chosen on all 14, and the held-out average must stay close to the in-sample one.

struct Loaded {
    rs::Scene scene;  // opened with the fit off: the mesh, its bounds and the template chosen below
    std::vector<glm::vec3> joints;
    rs::WidgetTemplate tmpl;
};

const Loaded& loaded(const Character& c) {
    static std::map<std::string, std::unique_ptr<Loaded>> cache;
    auto& l = cache[c.name];
    if (!l) {
        l = std::make_unique<Loaded>();
        rs::OpenOptions off;
        off.fit = false;
        l->scene = rs::open_scene(rs::test::shared_asset(std::string(c.name) + ".glb"), off);
        const std::string kind = rs::choose_template(l->scene.mesh, rs::guess_template(l->scene.bounds));
        l->scene.project.template_name = kind;
        l->tmpl = rs::load_template(rs::template_path(kind));
        const std::string file = rs::test::shared_asset(std::string(c.name) + ".joints.json");
        const rs::json all = rs::parse_json(rs::test::read_file(file), file);
        for (const rs::json& j : all.at("joints"))
            if (j.value("deforming", true))
                l->joints.emplace_back(j.at("position")[0].get<float>(), j.at("position")[1].get<float>(), j.at("position")[2].get<float>());
    }
    return *l;
}

float score_with(const Character& c, const rs::FitParams& params) {
    const Loaded& l = loaded(c);
    rs::Scene scene = l.scene;
    scene.project.widgets = rs::place_and_fit(l.tmpl, scene.mesh, scene.bounds, true, scene.fit, params);
    const rs::RigBuildOutput out = rs::build_scene_rig(scene);
    EXPECT_FALSE(l.joints.empty()) << c.name;
    EXPECT_FALSE(out.result.rig.skeleton.joints.empty()) << c.name;
    double sum = 0.0;
    for (const glm::vec3& p : l.joints) {
        float best = std::numeric_limits<float>::max();
        for (const rs::Joint& k : out.result.rig.skeleton.joints) best = std::min(best, glm::length(k.position() - p));
        sum += best;
    }
    return static_cast<float>(sum / static_cast<double>(l.joints.size())) / glm::length(scene.bounds.size());
}

struct Tuned {
    const char* name;
    float rs::FitParams::*field;
    const char* kind;  // the characters it acts on ("": all)
    std::vector<float> grid;
};

TEST(FitScore, LeaveOneOut) {
    if (rs::test::shared_asset("Fox.glb").empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    const std::vector<Tuned> tuned = {
        {"hip_above_crotch", &rs::FitParams::hip_above_crotch, "biped", {-0.04f, 0.0f, 0.04f, 0.08f, 0.12f}},
        {"shoulder_inset", &rs::FitParams::shoulder_inset, "biped", {-0.1f, -0.05f, 0.0f, 0.05f, 0.1f}},
        {"spine_height_in_body", &rs::FitParams::spine_height_in_body, "quadruped", {0.4f, 0.45f, 0.5f, 0.55f, 0.6f}},
        {"pelvis_inset", &rs::FitParams::pelvis_inset, "quadruped", {0.06f, 0.12f, 0.18f, 0.24f, 0.3f}},
        {"stifle_height", &rs::FitParams::stifle_height, "quadruped", {0.65f, 0.7f, 0.75f, 0.8f, 0.85f}},
        {"hock_height", &rs::FitParams::hock_height, "quadruped", {0.3f, 0.35f, 0.4f, 0.45f, 0.5f}},
        {"elbow_height", &rs::FitParams::elbow_height, "quadruped", {0.46f, 0.51f, 0.56f, 0.61f, 0.66f}},
        {"carpus_height", &rs::FitParams::carpus_height, "quadruped", {0.09f, 0.14f, 0.19f, 0.24f, 0.29f}},
        {"pull_reach", &rs::FitParams::pull_reach, "", {3.0f, 4.0f, 5.0f, 6.0f, 8.0f}},
    };
    const size_t n = std::size(kCharacters);
    const rs::FitParams defaults;
    // score[param][value][character], NaN where the constant does not act on the character.
    std::vector<std::vector<std::vector<float>>> score(tuned.size());
    for (size_t p = 0; p < tuned.size(); ++p)
        for (float v : tuned[p].grid) {
            std::vector<float> row(n, std::nanf(""));
            rs::FitParams params = defaults;
            params.*tuned[p].field = v;
            for (size_t c = 0; c < n; ++c)
                if (!*tuned[p].kind || std::string(kCharacters[c].kind) == tuned[p].kind) row[c] = score_with(kCharacters[c], params);
            score[p].push_back(row);
        }
    const auto best_value = [&](size_t p, int held_out) {
        size_t best = 0;
        double best_mean = 1e9;
        for (size_t v = 0; v < tuned[p].grid.size(); ++v) {
            double sum = 0.0;
            int count = 0;
            for (size_t c = 0; c < n; ++c)
                if (static_cast<int>(c) != held_out && !std::isnan(score[p][v][c])) sum += score[p][v][c], ++count;
            if (count && sum / count < best_mean) best_mean = sum / count, best = v;
        }
        return tuned[p].grid[best];
    };
    for (size_t p = 0; p < tuned.size(); ++p) {
        std::printf("%-22s chosen on all: %.2f\n", tuned[p].name, best_value(p, -1));
        EXPECT_FLOAT_EQ(defaults.*tuned[p].field, best_value(p, -1)) << tuned[p].name << ": the default is not the value chosen on all";
    }
    double in_sample = 0.0, held_out = 0.0;
    float worst = 0.0f;
    for (size_t c = 0; c < n; ++c) {
        rs::FitParams params = defaults;
        for (size_t p = 0; p < tuned.size(); ++p) params.*tuned[p].field = best_value(p, static_cast<int>(c));
        const float s = score_with(kCharacters[c], params), s_all = score_with(kCharacters[c], defaults);
        std::printf("%-38s held out %5.2f%%  (all %5.2f%%)\n", kCharacters[c].name, 100.0f * s, 100.0f * s_all);
        held_out += s;
        in_sample += s_all;
        worst = std::max(worst, s);
    }
    std::printf("leave-one-out average %.2f%% (in-sample %.2f%%), worst %.2f%%\n", 100.0 * held_out / n, 100.0 * in_sample / n,
                100.0f * worst);
    EXPECT_LE(held_out / n, in_sample / n + 0.001);
    EXPECT_NEAR(held_out / n, 0.0224, 0.0005);  // the figure the README gives
    EXPECT_LE(held_out / n, kTargetAverage);
}

}  // namespace
