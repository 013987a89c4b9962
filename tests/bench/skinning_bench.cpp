// CPU skinning of a 100,000-vertex mesh with 4 influences per vertex over 74 bones (the
// biped's joint count), one pose per iteration, one core. Goal: under 1 ms (LBS).
#include "core/skin/skinning.h"

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

using namespace rs;

namespace {

struct Fixture {
    std::vector<glm::vec3> positions, normals, out_p, out_n;
    std::vector<glm::mat4> matrices;
    SkinWeights weights;
    explicit Fixture(size_t n) : positions(n), normals(n), out_p(n), out_n(n), matrices(74) {
        std::mt19937 rng(1);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        std::uniform_int_distribution<int> bone(0, 73);
        weights.slots = 4;
        weights.bones.resize(n * 4);
        weights.weights.resize(n * 4);
        for (size_t v = 0; v < n; ++v) {
            positions[v] = {u(rng), u(rng), u(rng)};
            normals[v] = glm::normalize(positions[v] + glm::vec3(1e-3f));
            const float w[4] = {0.55f, 0.25f, 0.15f, 0.05f};
            for (int i = 0; i < 4; ++i) {
                weights.bones[v * 4 + i] = uint16_t(bone(rng));
                weights.weights[v * 4 + i] = w[i];
            }
        }
        for (size_t j = 0; j < matrices.size(); ++j)
            matrices[j] = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng)) * 0.1f), u(rng), glm::normalize(glm::vec3(u(rng), u(rng), 1.0f)));
    }
};

void BM_SkinLinear(benchmark::State& state) {
    Fixture f(100000);
    for (auto _ : state) {
        skin_linear(f.weights, f.matrices, f.positions, f.normals, f.out_p, f.out_n);
        benchmark::DoNotOptimize(f.out_p.data());
    }
}

void BM_SkinDualQuaternion(benchmark::State& state) {
    Fixture f(100000);
    for (auto _ : state) {
        skin_dual_quaternion(f.weights, f.matrices, f.positions, f.normals, f.out_p, f.out_n);
        benchmark::DoNotOptimize(f.out_p.data());
    }
}

}  // namespace

BENCHMARK(BM_SkinLinear)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinDualQuaternion)->Unit(benchmark::kMillisecond);
