// Animation speed: baking a 10-second clip at 60 fps (600 frames) of the bundled biped for
// export, every control keyed on 5 frames (smooth): per frame the clip sampled, the rig
// evaluated and each deform joint read relative to its parent. The budget: 20 ms.
// BakeAndKeepKeys adds what the glTF export does on top (keep_keys.h): the probing of every
// control channel and attribute at two poses, and the check of the kept channels.
#include "core/anim/key_ops.h"
#include "core/anim/sample_clip.h"
#include "core/export/bake_clip.h"
#include "core/export/keep_keys.h"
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

// A bundled sample's rig, its export skeleton and the ten-second clip.
struct Baking {
    Rig rig;
    ExportSkeleton skeleton;
    Clip clip;
    RigPose base;
    explicit Baking(const char* sample)
        : rig(build_scene_rig(open_scene(bundled_sample(sample))).result.rig), skeleton(export_skeleton(rig.skeleton)),
          clip(ten_seconds(rig)), base(rest_pose(rig)) {}
};

void BM_BakeTenSecondsAt60(benchmark::State& bench, const char* sample) {
    const Baking b(sample);
    for (auto _ : bench) {
        BakedClip baked = bake_clip(b.rig, b.skeleton, b.clip, b.base);
        benchmark::DoNotOptimize(baked.frames.data());
    }
    bench.counters["frames"] = double(b.clip.frame_count());
    bench.counters["curves"] = double(bind_clip(b.rig, b.clip).curves.size());
    bench.counters["joints"] = double(b.skeleton.joints.size());
}

void BM_BakeAndKeepKeysTenSecondsAt60(benchmark::State& bench, const char* sample) {
    const Baking b(sample);
    size_t kept = 0;
    for (auto _ : bench) {
        BakedClip baked = bake_clip(b.rig, b.skeleton, b.clip, b.base);
        keep_keys(b.rig, b.skeleton, b.clip, b.base, baked);
        kept = 0;
        for (size_t e = 0; e < baked.rotation_keys.size(); ++e) kept += !baked.translation_keys[e].empty() + !baked.rotation_keys[e].empty();
        benchmark::DoNotOptimize(baked.frames.data());
    }
    bench.counters["kept_channels"] = double(kept);
    bench.counters["channels"] = double(2 * b.skeleton.joints.size());
}

}  // namespace

BENCHMARK_CAPTURE(BM_BakeAndKeepKeysTenSecondsAt60, biped, "biped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BakeAndKeepKeysTenSecondsAt60, quadruped, "quadruped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BakeTenSecondsAt60, biped, "biped")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BakeTenSecondsAt60, quadruped, "quadruped")->Unit(benchmark::kMillisecond);
