// The study behind core/skin/weight_params.h: scores WeightParams on the 14 skinned shared
// characters (mean L1 to the artist's weights, Blender's figure beside) and chooses them by
// leave-one-out over a grid. Not a test: run it when changing the weights.
//   weights_study                     the defaults, per character, with the treated bones
//   weights_study heat=2 bias=0.4     other values (keys: heat bias prune stop drop entry sym branch=0|1 rigid)
//   weights_study --grid [A.glb ...]  the grid, the all-in choice and the leave-one-out figures (with
//                                     skinned files from elsewhere among the characters)
//   SCORES=grid.csv weights_study --grid   also writes every setting's score per character
//   weights_study --blender           Blender's figures on the 14 recomputed, beside the README's
//   weights_study --unseen [k=v ...] A.glb ...  skinned files nobody tuned on: ours and Blender's bone heat
//                                     (run here) against the file's own weights, on its skeleton
//   DETAIL=NAME [ROWS=n] weights_study ...  also each bone's summed weight, artist's and ours, for
//                                     the characters whose name contains NAME (12 rows, or n)
#include "support/blender_heat.h"
#include "support/weight_references.h"

#include "core/skin/heat_weights.h"
#include "core/skin/weights_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <cstdlib>
#include <numeric>
#include <string>

using namespace rs;

namespace {


// Per bone, the summed weight over the vertices (artist, ours), largest differences first.
void print_masses(const test::WeightCase& c, const WeightParams& p) {
    WeightOptions o;
    o.params = p;
    const auto ours = weights_by_name(c.bones, compute_skin_weights(c.mesh, c.bones, o));
    std::map<std::string, std::pair<double, double>> mass;
    for (size_t v = 0; v < ours.size(); ++v) {
        if (c.artist[v].empty()) continue;
        double total = 0.0;
        for (const auto& [b, w] : c.artist[v]) total += w;
        for (const auto& [b, w] : c.artist[v]) mass[b].first += w / total;
        for (const auto& [b, w] : ours[v]) mass[b].second += w;
    }
    std::vector<std::pair<std::string, std::pair<double, double>>> rows(mass.begin(), mass.end());
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return std::abs(a.second.first - a.second.second) > std::abs(b.second.first - b.second.second);
    });
    const size_t shown = std::min<size_t>(rows.size(), std::getenv("ROWS") ? size_t(std::atoi(std::getenv("ROWS"))) : 12);
    for (size_t i = 0; i < shown; ++i)
        std::printf("    %-24s artist %7.1f  ours %7.1f\n", rows[i].first.c_str(), rows[i].second.first, rows[i].second.second);
}

void print_one(const std::vector<test::WeightCase>& cases, const WeightParams& p) {
    double sum = 0.0;
    int better = 0;
    for (const auto& c : cases) {
        WeightReport r;
        const double l1 = test::weight_score(c, p, &r);
        sum += l1, better += l1 < c.blender_l1;
        std::printf("%-40s %.4f  (Blender %.3f)%s%s\n", c.name.c_str(), l1, c.blender_l1, l1 < c.blender_l1 ? "" : "  WORSE",
                    r.symmetric ? "  (symmetrized)" : "");
        for (const BoneTreatment& t : r.bones) std::printf("    %s: %s\n", t.bone.c_str(), t.treatment.c_str());
        if (std::getenv("DETAIL") && c.name.find(std::getenv("DETAIL")) != std::string::npos) print_masses(c, p);
    }
    std::printf("mean %.4f, below Blender on %d of %zu\n", sum / double(cases.size()), better, cases.size());
}

// The whole grid as CSV (setting, then one column per character), to compare choice rules.
void write_scores(const char* path, const std::vector<WeightParams>& settings, const std::vector<std::vector<double>>& scores,
                  const std::vector<test::WeightCase>& cases) {
    FILE* f = std::fopen(path, "w");
    if (!f) return;
    std::fprintf(f, "setting");
    for (const auto& c : cases) std::fprintf(f, ",%s (Blender %.3f)", c.name.c_str(), c.blender_l1);
    for (size_t s = 0; s < settings.size(); ++s) {
        std::fprintf(f, "\n\"%s\"", test::describe(settings[s]).c_str());
        for (double v : scores[s]) std::fprintf(f, ",%.5f", v);
    }
    std::fprintf(f, "\n");
    std::fclose(f);
}

void grid(const std::vector<test::WeightCase>& cases) {
    const std::vector<WeightParams> settings = test::weight_grid();
    const std::vector<std::vector<double>> scores = test::grid_scores(settings, cases);
    for (size_t s = 0; s < settings.size(); ++s)
        std::printf("%-80s mean %.4f\n", test::describe(settings[s]).c_str(),
                    std::accumulate(scores[s].begin(), scores[s].end(), 0.0) / double(cases.size()));
    if (const char* path = std::getenv("SCORES")) write_scores(path, settings, scores, cases);
    const test::LeaveOneOut loo = test::leave_one_out(scores, cases);
    std::printf("\nchosen on all %zu: %s\n", cases.size(), test::describe(settings[loo.all_in]).c_str());
    std::printf("%-40s %8s %8s %8s\n", "character", "all-in", "LOO", "Blender");
    double all = 0.0, held = 0.0;
    int below_all = 0, below_held = 0;
    for (size_t c = 0; c < cases.size(); ++c) {
        const double a = scores[loo.all_in][c], h = loo.held_out[c];
        all += a, held += h, below_all += a < cases[c].blender_l1, below_held += h < cases[c].blender_l1;
        std::printf("%-40s %8.3f %8.3f %8.3f   (LOO chose: %s)\n", cases[c].name.c_str(), a, h, cases[c].blender_l1,
                    test::describe(settings[loo.chosen[c]]).c_str());
    }
    std::printf("mean %.4f all-in (%d below Blender), %.4f leave-one-out (%d below)\n", all / double(cases.size()), below_all,
                held / double(cases.size()), below_held);
}

// Blender 3.4's bone heat on each case's bones (one Blender run), scored as ours is: mean L1 to
// the case's reference weights. Empty, with the problem printed, when Blender did not run.
std::vector<double> blender_figures(const std::vector<test::WeightCase>& cases) {
    std::vector<test::BlenderInput> inputs;
    for (const auto& c : cases) inputs.push_back({&c.mesh, c.bones});
    const test::BlenderWeights blender = test::blender_bone_heat(inputs);
    if (!blender.problem.empty()) {
        std::printf("Blender: %s\n", blender.problem.c_str());
        return {};
    }
    std::vector<double> out;
    for (size_t i = 0; i < cases.size(); ++i)
        out.push_back(mean_l1_distance(weights_by_name(cases[i].bones, blender.weights[i]), cases[i].artist));
    return out;
}

// Skinned files from elsewhere as cases: each file's own weights are the reference, and
// Blender's bone heat on the same bones the figure to beat.
std::vector<test::WeightCase> cases_from_files(const std::vector<std::string>& paths) {
    std::vector<test::WeightCase> cases;
    for (const std::string& path : paths) {
        try {
            cases.push_back(test::weight_case_from_gltf(path));
        } catch (const std::exception& e) {
            std::printf("%s: skipped: %s\n", path.c_str(), e.what());
        }
    }
    const std::vector<double> blender = blender_figures(cases);
    if (blender.size() != cases.size()) return {};
    for (size_t i = 0; i < cases.size(); ++i) cases[i].blender_l1 = blender[i];
    return cases;
}

// Blender's figures on the 14 recomputed here, as cases_from_files computes them for other
// files, beside the figures of ../shared/assets/README.md: the same procedure must give the same.
int blender_check(const std::vector<test::WeightCase>& cases) {
    const std::vector<double> blender = blender_figures(cases);
    if (blender.size() != cases.size()) return 1;
    for (size_t i = 0; i < cases.size(); ++i)
        std::printf("%-40s Blender here %.3f, in the README %.3f\n", cases[i].name.c_str(), blender[i], cases[i].blender_l1);
    return 0;
}

// Characters the constants were not chosen on, scored with `params`.
int unseen(const std::vector<std::string>& paths, const WeightParams& params) {
    const std::vector<test::WeightCase> cases = cases_from_files(paths);
    double ours_sum = 0.0, blender_sum = 0.0;
    int below = 0;
    for (const test::WeightCase& c : cases) {
        WeightReport report;
        const double ours = test::weight_score(c, params, &report);
        ours_sum += ours, blender_sum += c.blender_l1, below += ours < c.blender_l1;
        size_t deforming = 0;
        for (const Bone& b : c.bones) deforming += b.deform;
        std::printf("%-40s %6zu vertices %4zu bones (%zu deforming): ours %.3f, Blender %.3f%s\n", c.name.c_str(),
                    c.mesh.vertex_count(), c.bones.size(), deforming, ours, c.blender_l1, ours < c.blender_l1 ? "" : "  WORSE");
        for (const BoneTreatment& t : report.bones) std::printf("    %s: %s\n", t.bone.c_str(), t.treatment.c_str());
        size_t rigid = 0;
        for (const PieceReport& piece : report.pieces) rigid += !piece.moves_with.empty();
        std::printf("    %zu of %zu pieces moving wholly with one bone\n", rigid, report.pieces.size());
        if (std::getenv("DETAIL") && c.name.find(std::getenv("DETAIL")) != std::string::npos) print_masses(c, params);
    }
    if (!cases.empty())
        std::printf("mean ours %.3f, Blender %.3f; below Blender on %d of %zu\n", ours_sum / double(cases.size()),
                    blender_sum / double(cases.size()), below, cases.size());
    return cases.empty() ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "--unseen") {
        WeightParams p;
        std::vector<std::string> files;
        for (int i = 2; i < argc; ++i)
            if (!test::set_weight_param(p, argv[i])) files.push_back(argv[i]);
        return unseen(files, p);
    }
    std::vector<test::WeightCase> cases = test::load_weight_cases();
    if (cases.empty()) return std::printf("../shared/assets is absent\n"), 1;
    if (argc == 2 && std::string(argv[1]) == "--blender") return blender_check(cases);
    if (argc >= 2 && std::string(argv[1]) == "--grid") {
        for (test::WeightCase& c : cases_from_files(std::vector<std::string>(argv + 2, argv + argc))) cases.push_back(std::move(c));
        return grid(cases), 0;
    }
    WeightParams p;
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) != "--grid" && !test::set_weight_param(p, argv[i])) return std::printf("bad argument %s\n", argv[i]), 1;
    print_one(cases, p);
    return 0;
}
