// load_mesh's cost per format on the same character: CesiumMan as .glb (tinygltf) and as the
// Blender-written .fbx and .dae of ../shared/assets/exchange/ (Assimp), and the other exchange
// characters' FBX; and finding the mirror plane on opening (core/geom/mirror_plane.h), on the
// makehuman body (13,380 vertices) moved 0.5 off centre.
#include "core/fit/facing.h"
#include "core/geom/mirror_plane.h"
#include "core/io/mesh_load.h"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace rs;

namespace {

const std::string kShared = RIGSTUDIO_SHARED_ASSETS;

void BM_LoadMesh(benchmark::State& state, const char* file) {
    const std::string path = kShared + "/" + file;
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("../shared/assets is absent");
        return;
    }
    size_t vertices = 0;
    for (auto _ : state) {
        const Mesh mesh = load_mesh(path);
        vertices = mesh.vertex_count();
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    state.counters["vertices"] = double(vertices);
}
void BM_FindMirrorPlane(benchmark::State& state) {
    const std::string path = kShared + "/makehuman_body.obj";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("../shared/assets is absent");
        return;
    }
    Mesh mesh = load_mesh(path);
    shift_x(mesh, 0.5f);
    float plane = 0.0f;
    for (auto _ : state) benchmark::DoNotOptimize(plane = find_mirror_plane(mesh));
    state.counters["vertices"] = double(mesh.vertex_count());
    state.counters["plane"] = double(plane);
}
BENCHMARK(BM_FindMirrorPlane)->Unit(benchmark::kMillisecond);
// Which way the makehuman body faces, turned a quarter (sideways): the two mirror planes, the
// legs and their feet (core/fit/facing.h), as opening a mesh without axes does.
void BM_FindFacing(benchmark::State& state) {
    const std::string path = kShared + "/makehuman_body.obj";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("../shared/assets is absent");
        return;
    }
    Mesh mesh = load_mesh(path);
    turn_about_up(mesh, 1);
    int turns = 0;
    for (auto _ : state) benchmark::DoNotOptimize(turns = find_facing(mesh).quarter_turns);
    state.counters["vertices"] = double(mesh.vertex_count());
    state.counters["turns"] = double(turns);
}
BENCHMARK(BM_FindFacing)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_glb, "CesiumMan.glb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_fbx, "exchange/CesiumMan.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_dae, "exchange/CesiumMan.dae")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, Fox_fbx, "exchange/Fox.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, Wolf_fbx, "exchange/Quaternius_Wolf.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, ModularMen_fbx, "exchange/Quaternius_ModularMen_Casual.fbx")->Unit(benchmark::kMillisecond);

}  // namespace
