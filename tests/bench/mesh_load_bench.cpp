// load_mesh's cost per format on the same character: CesiumMan as .glb (tinygltf) and as the
// Blender-written .fbx and .dae of ../shared/assets/exchange/ (Assimp), and the other exchange
// characters' FBX; and on the makehuman body (13,380 vertices), what opening a mesh without
// axes finds from its shape: its mirror plane (moved 0.5 off centre), its facing and its up.
#include "core/fit/facing.h"
#include "core/fit/upright.h"
#include "core/geom/mirror_plane.h"
#include "core/geom/mirror_yaw.h"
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
// The makehuman body, or false (and the benchmark skipped) when ../shared is absent.
bool load_makehuman(benchmark::State& state, Mesh& mesh) {
    const std::string path = kShared + "/makehuman_body.obj";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("../shared/assets is absent");
        return false;
    }
    mesh = load_mesh(path);
    state.counters["vertices"] = double(mesh.vertex_count());
    return true;
}
void BM_FindMirrorPlane(benchmark::State& state) {
    Mesh mesh;
    if (!load_makehuman(state, mesh)) return;
    shift_x(mesh, 0.5f);
    float plane = 0.0f;
    for (auto _ : state) benchmark::DoNotOptimize(plane = find_mirror_plane(mesh));
    state.counters["plane"] = double(plane);
}
BENCHMARK(BM_FindMirrorPlane)->Unit(benchmark::kMillisecond);
// Which way the makehuman body faces, turned a quarter (sideways): the two mirror planes, the
// legs and their feet (core/fit/facing.h), as opening a mesh without axes does.
void BM_FindFacing(benchmark::State& state) {
    Mesh mesh;
    if (!load_makehuman(state, mesh)) return;
    turn_about_up(mesh, 1);
    int turns = 0;
    for (auto _ : state) benchmark::DoNotOptimize(turns = find_facing(mesh).quarter_turns);
    state.counters["turns"] = double(turns);
}
BENCHMARK(BM_FindFacing)->Unit(benchmark::kMillisecond);
// Which axis is up on the makehuman body lying face down (as a +Z-up OBJ reads +Y up): its
// legs found and measured read as it is and stood up (core/fit/upright.h).
void BM_FindUpright(benchmark::State& state) {
    Mesh mesh;
    if (!load_makehuman(state, mesh)) return;
    for (glm::vec3& p : mesh.positions) p = {p.x, -p.z, p.y};
    for (glm::vec3& n : mesh.normals) n = {n.x, -n.z, n.y};
    int z_up = 0;  // an int: DoNotOptimize may leave a bool's other bits as they were
    for (auto _ : state) benchmark::DoNotOptimize(z_up = find_upright(mesh).z_up ? 1 : 0);
    state.counters["z_up"] = double(z_up);
}
BENCHMARK(BM_FindUpright)->Unit(benchmark::kMillisecond);
// The turn about up that squares the makehuman body (core/geom/mirror_yaw.h): square as it is
// (the scan alone), and modelled turned 20 degrees (the scan and the pairs' refinement).
void BM_FindMirrorYaw(benchmark::State& state) {
    Mesh mesh;
    if (!load_makehuman(state, mesh)) return;
    yaw_about_up(mesh, float(state.range(0)));
    MirrorYaw yaw;
    for (auto _ : state) {
        yaw = find_mirror_yaw(mesh);
        benchmark::DoNotOptimize(yaw);  // the struct: DoNotOptimize on a float garbled it (GCC 12, a register alternative)
    }
    state.counters["degrees"] = double(yaw.degrees);
}
BENCHMARK(BM_FindMirrorYaw)->Arg(0)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_glb, "CesiumMan.glb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_fbx, "exchange/CesiumMan.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_dae, "exchange/CesiumMan.dae")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, Fox_fbx, "exchange/Fox.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, Wolf_fbx, "exchange/Quaternius_Wolf.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, ModularMen_fbx, "exchange/Quaternius_ModularMen_Casual.fbx")->Unit(benchmark::kMillisecond);

}  // namespace
