// load_mesh's cost per format on the same character: CesiumMan as .glb (tinygltf) and as the
// Blender-written .fbx and .dae of ../shared/assets/exchange/ (Assimp), and the other exchange
// characters' FBX.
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
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_glb, "CesiumMan.glb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_fbx, "exchange/CesiumMan.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, CesiumMan_dae, "exchange/CesiumMan.dae")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, Fox_fbx, "exchange/Fox.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, Wolf_fbx, "exchange/Quaternius_Wolf.fbx")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LoadMesh, ModularMen_fbx, "exchange/Quaternius_ModularMen_Casual.fbx")->Unit(benchmark::kMillisecond);

}  // namespace
