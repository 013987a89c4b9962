// Rig speed: one full evaluation of each sample's rig (every control and attribute moved),
// and the whole build from widgets (skeleton, modules, compile; weights excluded).
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/build_rig.h"
#include "core/rig/evaluate.h"

#include <benchmark/benchmark.h>

using namespace rs;

namespace {

void BM_Evaluate(benchmark::State& bench, const char* sample) {
    const Scene scene = open_scene(bundled_sample(sample));
    const Rig rig = build_scene_rig(scene).result.rig;
    RigPose pose = rest_pose(rig);
    for (size_t c = 0; c < rig.controls.size(); ++c) pose.channels[c].rotate = {3.0f, -5.0f, 7.0f};
    for (size_t a = 0; a < rig.attributes.size(); ++a)
        pose.attributes[a] = rig.attributes[a].unit == AttributeUnit::Degrees ? 20.0f : rig.attributes[a].max;
    RigState state;
    state.resize(rig);
    for (auto _ : bench) {
        evaluate(rig, pose, state);
        benchmark::DoNotOptimize(state.world.data());
    }
    bench.counters["nodes"] = double(rig.nodes.size());
    bench.counters["steps"] = double(rig.steps.size());
    bench.counters["joints"] = double(rig.skeleton.joints.size());
}

void BM_Build(benchmark::State& bench, const char* sample) {
    const Scene scene = open_scene(bundled_sample(sample));
    const WidgetSet defaults = default_widgets(scene);
    for (auto _ : bench) {
        BuildResult r = build_rig(scene.project.widgets, &defaults);
        benchmark::DoNotOptimize(r.rig.nodes.data());
    }
}

}  // namespace

BENCHMARK_CAPTURE(BM_Evaluate, biped, "biped")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Evaluate, quadruped, "quadruped")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Build, biped, "biped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Build, quadruped, "quadruped")->Unit(benchmark::kMillisecond);
