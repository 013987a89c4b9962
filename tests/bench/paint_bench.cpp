// One weight-painting dab on a 50,000-vertex mesh (a UV sphere, 224 x 224 vertices, 4
// influences of 16 joints): the stroke's core work, which the heat map and the skin then
// re-upload. Goal: at most 2 ms per dab. The counter `touched` is the vertices a dab changed
// (a 5 cm brush on the sphere of radius 1 m, a 25 cm one); X-mirror paints twice as many.
#include "core/skin/paint_brush.h"

#include <benchmark/benchmark.h>
#include <algorithm>
#include <cmath>

using namespace rs;

namespace {

constexpr int kRings = 224;

Mesh sphere() {
    Mesh m;
    for (int i = 0; i < kRings; ++i)
        for (int j = 0; j < kRings; ++j) {
            const float theta = 3.14159265f * (float(i) + 0.5f) / float(kRings), phi = 6.2831853f * float(j) / float(kRings);
            m.positions.push_back({std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
        }
    for (int i = 0; i + 1 < kRings; ++i)
        for (int j = 0; j < kRings; ++j) {
            const uint32_t a = uint32_t(i * kRings + j), b = uint32_t(i * kRings + (j + 1) % kRings);
            const uint32_t c = a + kRings, d = b + kRings;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    return m;
}

SkinWeights weights_for(const Mesh& m) {
    SkinWeights w;
    w.slots = 4;
    for (const glm::vec3& p : m.positions) {
        const int band = std::clamp(int((p.y + 1.0f) * 8.0f), 0, 15);
        const float t = (p.y + 1.0f) * 8.0f - float(band);
        const uint16_t next = uint16_t(std::min(band + 1, 15));
        w.bones.insert(w.bones.end(), {uint16_t(band), next, uint16_t((band + 5) % 16), uint16_t((band + 9) % 16)});
        w.weights.insert(w.weights.end(), {0.6f * (1.0f - t) + 0.1f, 0.6f * t + 0.1f, 0.1f, 0.1f});
    }
    return w;
}

void run(benchmark::State& state, BrushTool tool, float radius, bool mirror) {
    const Mesh mesh = sphere();
    WeightPainter painter(make_paint_surface(mesh));
    const SkinWeights start = weights_for(mesh);
    SkinWeights w = start;
    Brush brush;
    brush.tool = tool, brush.radius = radius, brush.strength = 0.02f, brush.x_mirror = mirror;
    Dab dab;
    dab.joint = 8;
    size_t touched = 0;
    int k = 0;
    const std::vector<int> twins(16, -1);
    for (auto _ : state) {
        state.PauseTiming();  // every dab on the same weights, so none saturates
        std::copy(start.weights.begin(), start.weights.end(), w.weights.begin());
        std::copy(start.bones.begin(), start.bones.end(), w.bones.begin());
        state.ResumeTiming();
        const float a = 0.05f * float(k++ % 40);  // along the equator
        dab.centre = glm::vec3(std::cos(a), 0.02f, std::sin(a));
        touched = painter.dab(w, brush, dab, {}, twins).size();
        benchmark::DoNotOptimize(w.weights.data());
    }
    state.counters["vertices"] = double(mesh.vertex_count());
    state.counters["touched"] = double(touched);
}

void BM_DabAdd5cm(benchmark::State& s) { run(s, BrushTool::Add, 0.05f, false); }
void BM_DabAdd25cm(benchmark::State& s) { run(s, BrushTool::Add, 0.25f, false); }
void BM_DabAdd60cm(benchmark::State& s) { run(s, BrushTool::Add, 0.6f, false); }
void BM_DabSmooth25cm(benchmark::State& s) { run(s, BrushTool::Smooth, 0.25f, false); }
void BM_DabBlur25cm(benchmark::State& s) { run(s, BrushTool::Blur, 0.25f, false); }
void BM_DabAdd25cmMirrored(benchmark::State& s) { run(s, BrushTool::Add, 0.25f, true); }

}  // namespace

BENCHMARK(BM_DabAdd5cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DabAdd25cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DabAdd60cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DabSmooth25cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DabBlur25cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DabAdd25cmMirrored)->Unit(benchmark::kMillisecond);
