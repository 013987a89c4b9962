// Writing an export of the bundled biped (18,972 vertices, 60 joints, the current pose) once
// it is built and bound: the glTF binary and the FBX writers, each to a file in /tmp (the
// content gathered, the file encoded and written atomically).
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"

#include <benchmark/benchmark.h>
#include <cstdio>
#include <unistd.h>

using namespace rs;

namespace {

struct Built {
    Scene scene = open_scene(bundled_sample("biped"));
    Rig rig = build_scene_rig(scene).result.rig;
    SkinWeights weights = bind_skin(scene.mesh, rig.skeleton);
};

void bench_export(benchmark::State& state, const char* extension) {
    static const Built built;
    const std::string out = "/tmp/rigstudio_export_bench_" + std::to_string(getpid()) + extension;
    const RigPose pose = rest_pose(built.rig);
    size_t bytes = 0;
    for (auto _ : state) bytes = export_scene(built.scene, built.rig, pose, built.weights, {}, out).bytes;
    state.counters["MB"] = double(bytes) / 1e6;
    std::remove(out.c_str());
}

void BM_ExportGlb(benchmark::State& state) { bench_export(state, ".glb"); }
void BM_ExportFbx(benchmark::State& state) { bench_export(state, ".fbx"); }

}  // namespace

BENCHMARK(BM_ExportGlb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportFbx)->Unit(benchmark::kMillisecond);
