// Animation speed: baking a 10-second clip at 60 fps (600 frames) of the bundled biped for
// export, every control keyed on 5 frames (smooth): per frame the clip sampled, the rig
// evaluated and each deform joint read relative to its parent. The budget: 20 ms.
#include "core/anim/key_ops.h"
#include "core/anim/sample_clip.h"
#include "core/export/bake_clip.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"

#include <benchmark/benchmark.h>

using namespace rs;

namespace {

Clip ten_seconds(const Rig& rig) {
    Clip clip;
    clip.name = "ten_seconds";
    clip.fps = 60;
    clip.start = 1;
    clip.end = 600;
    for (int k = 0; k < 5; ++k) {
        RigPose pose = rest_pose(rig);
        const float s = k % 2 ? 1.0f : -1.0f;
        for (ControlChannels& ch : pose.channels) ch.rotate = s * glm::vec3(4.0f, -6.0f, 8.0f);
        for (size_t a = 0; a < rig.attributes.size(); ++a)
            if (rig.attributes[a].unit == AttributeUnit::Degrees) pose.attributes[a] = s * 15.0f;
        set_keys_on_all(rig, clip, pose, 1.0f + 149.75f * float(k), Interpolation::Smooth);
    }
    return clip;
}

void BM_BakeTenSecondsAt60(benchmark::State& bench, const char* sample) {
    const Scene scene = open_scene(bundled_sample(sample));
    const Rig rig = build_scene_rig(scene).result.rig;
    const ExportSkeleton skeleton = export_skeleton(rig.skeleton);
    const Clip clip = ten_seconds(rig);
    const RigPose base = rest_pose(rig);
    for (auto _ : bench) {
        BakedClip baked = bake_clip(rig, skeleton, clip, base);
        benchmark::DoNotOptimize(baked.frames.data());
    }
    bench.counters["frames"] = double(clip.frame_count());
    bench.counters["curves"] = double(bind_clip(rig, clip).curves.size());
    bench.counters["joints"] = double(skeleton.joints.size());
}

}  // namespace

BENCHMARK_CAPTURE(BM_BakeTenSecondsAt60, biped, "biped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BakeTenSecondsAt60, quadruped, "quadruped")->Unit(benchmark::kMillisecond);
