// The auto-fit's cost on load (budget: 200 ms for a 50,000-vertex mesh, issue #11): the
// makehuman body (13,380 welded vertices) split once at edge midpoints (each triangle into
// four, about 53,000 vertices), then the shared characters as open_scene fits them.
#include "core/fit/auto_fit.h"
#include "core/io/mesh_load.h"
#include "core/project/scene.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

using namespace rs;

namespace {

const std::string kShared = RIGSTUDIO_SHARED_ASSETS;

// One 1-to-4 midpoint split; midpoints shared between the two triangles of an edge.
Mesh split_once(const Mesh& in) {
    Mesh out;
    out.positions = in.positions;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    const auto midpoint = [&](uint32_t a, uint32_t b) {
        const auto key = std::minmax(a, b);
        const auto [it, added] = mid.try_emplace({key.first, key.second}, static_cast<uint32_t>(out.positions.size()));
        if (added) out.positions.push_back(0.5f * (in.positions[a] + in.positions[b]));
        return it->second;
    };
    for (size_t t = 0; t + 2 < in.indices.size(); t += 3) {
        const uint32_t a = in.indices[t], b = in.indices[t + 1], c = in.indices[t + 2];
        const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        out.indices.insert(out.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    return out;
}

void BM_FitMakehumanSplit(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) {
        state.SkipWithError("../shared/assets/makehuman_body.obj is absent");
        return;
    }
    const Mesh mesh = split_once(load_mesh(kShared + "/makehuman_body.obj"));
    const Bounds bounds = compute_bounds(mesh);
    const WidgetTemplate t = load_template(template_path(choose_template(mesh, "biped")));
    for (auto _ : state) {
        FitReport report;
        const std::string kind = choose_template(mesh, "biped");
        WidgetSet set = place_and_fit(t, mesh, bounds, true, report);
        benchmark::DoNotOptimize(set.widgets.data());
        benchmark::DoNotOptimize(kind.data());
        if (!report.fitted) state.SkipWithError("the fit was skipped");
    }
    state.counters["vertices"] = static_cast<double>(mesh.positions.size());
}
BENCHMARK(BM_FitMakehumanSplit)->Unit(benchmark::kMillisecond);

void BM_OpenAndFitShared(benchmark::State& state, const char* file) {
    const std::string path = kShared + "/" + file;
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("../shared/assets is absent");
        return;
    }
    const Mesh mesh = load_mesh(path);
    const WidgetTemplate t = load_template(template_path(choose_template(mesh, "biped")));
    for (auto _ : state) {
        FitReport report;
        const std::string kind = choose_template(mesh, "biped");
        WidgetSet set = place_and_fit(t, mesh, compute_bounds(mesh), true, report);
        benchmark::DoNotOptimize(set.widgets.data());
        benchmark::DoNotOptimize(kind.data());
    }
}
BENCHMARK_CAPTURE(BM_OpenAndFitShared, CesiumMan, "CesiumMan.glb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OpenAndFitShared, Husky, "Quaternius_Husky.glb")->Unit(benchmark::kMillisecond);

}  // namespace
