#include "app/command_weights.h"

#include "app/command_common.h"
#include "core/base/atomic_write.h"
#include "core/base/json_util.h"
#include "core/io/mesh_load.h"
#include "core/skin/heat_weights.h"
#include "core/skin/weights_files.h"

#include <chrono>
#include <cstdio>

namespace rs {

// rigstudio weights MESH --skeleton SKEL.json --out WEIGHTS.json [--influences 4|8] [--report R.json]
int command_weights(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, {"--skeleton", "--out", "--influences", "--report", "--front", "--up"}, {});
    if (args.positional.size() != 1) throw UsageError("weights needs one MESH");
    if (!args.has("--skeleton") || !args.has("--out")) throw UsageError("weights needs --skeleton SKELETON.json and --out WEIGHTS.json");
    const std::string influences = args.get("--influences", "4");
    if (influences != "4" && influences != "8") throw UsageError("--influences must be 4 or 8");
    try {
        const auto t0 = std::chrono::steady_clock::now();
        Axes axes{args.get("--front", "+Z"), args.get("--up", "+Y")};
        const Mesh mesh = load_mesh(args.positional[0], axes);
        const std::vector<Bone> bones = load_skeleton_bones(args.get("--skeleton"));
        const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        WeightOptions options;
        options.max_influences = std::stoi(influences);
        int last = -1;
        options.progress = [&last](float f) {  // from worker threads: print each 10% once
            const int tenth = int(f * 10.0f);
            if (tenth != last) {
                last = tenth;
                std::fprintf(stderr, "\rrigstudio: weights %3d%%", tenth * 10);
            }
        };
        WeightReport report;
        const SkinWeights weights = compute_skin_weights(mesh, bones, options, &report);
        std::fprintf(stderr, "\rrigstudio: weights 100%%\n");
        save_weights_file(args.get("--out"), bones, weights, mesh.positions);
        report.timings_ms["load"] = load_ms;
        if (args.has("--report")) {
            json pieces = json::array();
            for (const PieceReport& p : report.pieces)
                pieces.push_back({{"vertices", p.vertices}, {"method", p.method}, {"reason", p.reason}, {"moves_with", p.moves_with}});
            json timings = json::object();
            for (const auto& [stage, ms] : report.timings_ms) timings[stage] = ms;
            json treated = json::array();
            for (const BoneTreatment& t : report.bones) treated.push_back({{"bone", t.bone}, {"treatment", t.treatment}});
            write_file_atomic(args.get("--report"), json({{"pieces", pieces}, {"timings_ms", timings}, {"vertices", mesh.vertex_count()},
                                                          {"bones", bones.size()}, {"bones_treated", treated},
                                                          {"symmetric", report.symmetric}}).dump(2) + "\n");
        }
        std::printf("wrote weights of %zu vertices for %zu bones to %s\n", mesh.vertex_count(), bones.size(), args.get("--out").c_str());
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "rigstudio: %s: %s\n", args.get("--skeleton").c_str(), e.what());
        return 1;
    } catch (const std::exception& e) {
        return report_error(e);
    }
    return 0;
}

}  // namespace rs
