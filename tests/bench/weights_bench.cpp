// Automatic weights: the makehuman body subdivided once with OpenMesh's Catmull-Clark
// (about 53,500 vertices) with its 163-bone skeleton (Blender 3.4 takes 8.9 s on this machine;
// goal under 1 s), the biped rig's own deform joints on that mesh, and the bundled samples.
#include "core/base/process_tuning.h"
#include "core/io/mesh_load.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/skin/heat_weights.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skin_weights.h"
#include "core/skin/weights_files.h"

#include "subdivided_makehuman.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

using namespace rs;

namespace {

const std::string kShared = RIGSTUDIO_SHARED_ASSETS;

std::string subdivided_makehuman(int times) { return bench::subdivided_makehuman(kShared, times); }

const Mesh& subdivided_mesh() {
    static const Mesh mesh = load_mesh(subdivided_makehuman(1));
    return mesh;
}

// `params`: the artist-skeleton constants, or on RigStudio's own bones the rig's, as the app uses.
void run(benchmark::State& state, const Mesh& mesh, const std::vector<Bone>& bones, int threads, const WeightParams& params = {}) {
    WeightOptions options;
    options.threads = threads;
    options.params = params;
    for (auto _ : state) {
        SkinWeights w = compute_skin_weights(mesh, bones, options);
        benchmark::DoNotOptimize(w.weights.data());
    }
    state.counters["vertices"] = double(mesh.vertex_count());
    state.counters["bones"] = double(bones.size());
}

void BM_WeightsMakehumanSubdivided163Bones(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) return state.SkipWithError("../shared/assets is absent");
    const Mesh& mesh = subdivided_mesh();
    static const std::vector<Bone> bones = load_skeleton_bones(kShared + "/makehuman_body.skel.json");
    run(state, mesh, bones, int(state.range(0)));
}

void BM_WeightsMakehumanSubdividedBipedRig(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) return state.SkipWithError("../shared/assets is absent");
    const Mesh& mesh = subdivided_mesh();
    // The biped template placed on the (decimetre) body, and the rig's deform joints.
    static const std::vector<Bone> bones = [] {
        Scene scene = open_scene(kShared + "/makehuman_body.obj", OpenOptions{std::string("biped"), std::nullopt, ""});
        return skeleton_bones(build_scene_rig(scene).result.rig.skeleton);
    }();
    run(state, mesh, bones, 2, rig_weight_params());
}

void BM_WeightsBundledSample(benchmark::State& state, const char* sample) {
    static std::map<std::string, std::pair<Mesh, std::vector<Bone>>> cache;
    auto& entry = cache[sample];
    if (entry.second.empty()) {
        Scene scene = open_scene(bundled_sample(sample));
        entry = {scene.mesh, skeleton_bones(build_scene_rig(scene).result.rig.skeleton)};
    }
    run(state, entry.first, entry.second, 2, rig_weight_params());
}

// The whole `rigstudio weights` command's work on the subdivided body and its 163 bones: load
// the OBJ and the skeleton, compute, write the weights file. The stages are counters (ms).
void BM_WeightsCommand(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) return state.SkipWithError("../shared/assets is absent");
    const std::string obj = subdivided_makehuman(int(state.range(0)));
    const std::string out = (std::filesystem::temp_directory_path() / "rigstudio_bench_weights.json").string();
    WeightReport report;
    size_t vertices = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const Mesh mesh = load_mesh(obj);
        const std::vector<Bone> bones = load_skeleton_bones(kShared + "/makehuman_body.skel.json");
        const auto t1 = std::chrono::steady_clock::now();
        WeightOptions options;
        options.threads = 2;
        report = WeightReport();
        const SkinWeights w = compute_skin_weights(mesh, bones, options, &report);
        const auto t2 = std::chrono::steady_clock::now();
        save_weights_file(out, bones, w, mesh.positions);
        report.timings_ms["load"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
        report.timings_ms["write"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t2).count();
        vertices = mesh.vertex_count();
    }
    for (const auto& [stage, ms] : report.timings_ms) state.counters[stage.substr(0, stage.find(' ')) + "_ms"] = ms;
    state.counters["vertices"] = double(vertices);
    std::filesystem::remove(out);
}

}  // namespace

BENCHMARK(BM_WeightsCommand)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WeightsMakehumanSubdivided163Bones)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WeightsMakehumanSubdividedBipedRig)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_WeightsBundledSample, biped, "biped")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_WeightsBundledSample, quadruped, "quadruped")->Unit(benchmark::kMillisecond)->Iterations(5);

// As the app does (app/main.cpp): huge pages and one OpenMP thread, set before the C
// libraries start (core/base/process_tuning.h), so the figures are the command's.
int main(int argc, char** argv) {
    rs::restart_tuned(argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
