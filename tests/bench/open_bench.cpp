// Opening a large mesh without axes, as the app does (open_scene): reading the OBJ, finding its
// up (core/fit/upright.h), its facing and mirror plane (core/fit/facing.h, the plane's vote in
// core/geom/mirror_plane.h), and its mirror yaw (core/geom/mirror_yaw.h), choosing the template and fitting it; and those stages alone, on
// the makehuman body subdivided once (53,514 vertices) and twice (321,074).
#include "core/fit/facing.h"
#include "core/fit/upright.h"
#include "core/geom/mirror_plane.h"
#include "core/geom/mirror_yaw.h"
#include "core/io/mesh_load.h"
#include "core/project/scene.h"
#include "subdivided_makehuman.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace rs;

namespace {

const std::string kShared = RIGSTUDIO_SHARED_ASSETS;

// The subdivided body's path (state.range(0) times), or "" (the benchmark skipped) when
// ../shared is absent.
std::string body(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) {
        state.SkipWithError("../shared/assets is absent");
        return "";
    }
    return bench::subdivided_makehuman(kShared, int(state.range(0)));
}

void BM_OpenLargeMesh(benchmark::State& state) {
    const std::string path = body(state);
    if (path.empty()) return;
    size_t vertices = 0, widgets = 0;
    for (auto _ : state) {
        const Scene scene = open_scene(path);
        vertices = scene.mesh.vertex_count(), widgets = scene.project.widgets.size();
    }
    state.counters["vertices"] = double(vertices);
    state.counters["widgets"] = double(widgets);
}
BENCHMARK(BM_OpenLargeMesh)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_LoadLargeMesh(benchmark::State& state) {
    const std::string path = body(state);
    if (path.empty()) return;
    for (auto _ : state) benchmark::DoNotOptimize(load_mesh(path).positions.data());
}
BENCHMARK(BM_LoadLargeMesh)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

// The stages that read the shape, on the mesh as loaded.
void BM_LargeMeshStage(benchmark::State& state, int stage) {
    const std::string path = body(state);
    if (path.empty()) return;
    const Mesh mesh = load_mesh(path);
    for (auto _ : state) {
        if (stage == 0) benchmark::DoNotOptimize(find_upright(mesh).z_up);
        if (stage == 1) benchmark::DoNotOptimize(find_facing(mesh).quarter_turns);
        if (stage == 2) benchmark::DoNotOptimize(find_mirror_plane(mesh));
        if (stage == 3) benchmark::DoNotOptimize(find_mirror_yaw(mesh));
    }
    state.counters["vertices"] = double(mesh.vertex_count());
}
BENCHMARK_CAPTURE(BM_LargeMeshStage, upright, 0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_LargeMeshStage, facing, 1)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_LargeMeshStage, mirror_plane, 2)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_LargeMeshStage, mirror_yaw, 3)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
