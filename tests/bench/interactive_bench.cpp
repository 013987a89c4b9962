// One interactive update, as the viewport does it while the user drags a control: set a new
// pose, evaluate the rig, skin the bundled sample mesh, draw one 1280x800 frame (x-ray mesh,
// bones and control curves) into an off-screen framebuffer and wait for it (glFinish).
// Two skinning paths: the viewport's GPU skinning (skinning matrices uploaded to the shader)
// and CPU linear blend skinning with the vertices uploaded. Goal: 60 updates per second under
// Xvfb's software renderer (run with xvfb-run -a). The weights are computed once, outside.
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/scene_renderer.h"

#include <GLFW/glfw3.h>
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

using namespace rs;

namespace {

constexpr int kWidth = 1280, kHeight = 800;

// Everything the viewport holds for one character, made once per benchmark.
struct Viewport {
    Scene scene;
    Rig rig;
    SkinWeights weights;
    std::vector<glm::mat4> inverse_bind, world, skin;
    std::vector<glm::vec3> positions, normals;
    RigState state;
    RigPose pose;
    Camera camera;
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<OffscreenTarget> framebuffer;
    int foot = -1, shoulder = -1;

    explicit Viewport(const std::string& sample) : scene(open_scene(bundled_sample(sample))) {
        rig = build_scene_rig(scene).result.rig;
        weights = bind_skin(scene.mesh, rig.skeleton);
        inverse_bind = inverse_bind_matrices(rig.skeleton);
        world.resize(inverse_bind.size());
        skin.resize(inverse_bind.size());
        positions.resize(scene.mesh.positions.size());
        normals.resize(scene.mesh.normals.size());
        state.resize(rig);
        pose = rest_pose(rig);
        camera.set_view(View::Persp);
        camera.frame(scene.bounds);
        renderer = std::make_unique<SceneRenderer>();
        renderer->set_mesh(scene.mesh);
        renderer->set_skin(weights);
        framebuffer = std::make_unique<OffscreenTarget>(kWidth, kHeight);
        for (const RigControl& c : rig.controls) {
            if (c.kind == "ik" && foot < 0) foot = rig.find_control(c.name);
            if (c.kind == "fk" && c.side == Side::Left && shoulder < 0 && c.name.find("shoulder") != std::string::npos)
                shoulder = rig.find_control(c.name);
        }
    }

    // A drag step: the IK control and the shoulder move a little every update.
    void evaluate_pose(int step) {
        const float t = float(step % 100) / 100.0f;
        pose.channels[foot].translate.y = 0.1f * t * rig.height;
        if (shoulder >= 0) pose.channels[shoulder].rotate.y = 40.0f * t;
        evaluate(rig, pose, state);
        for (size_t j = 0; j < world.size(); ++j) world[j] = joint_world(rig, state, int(j));
        skinning_matrices(world, inverse_bind, skin);
    }

    void draw(bool gpu_skin) {
        DrawOptions o;
        o.rig = &rig;
        o.rig_state = &state;
        o.skin_matrices = gpu_skin ? &skin : nullptr;
        renderer->draw(scene.project.widgets, scene.bounds, camera, kWidth, kHeight, o);
        glFinish();
    }
};

enum class Part { Update, DrawOnly, NoDraw };

// Part::Update is the whole interactive update; DrawOnly redraws an unchanged pose (GPU
// skinning) and NoDraw evaluates and skins on the CPU without drawing: the breakdown.
void run(benchmark::State& bench, const std::string& sample, bool gpu_skin, Part part = Part::Update) {
    GLFWwindow* window = create_gl_window(64, 64, "interactive bench", false);
    {
        Viewport v(sample);
        int step = 0;
        const auto t0 = std::chrono::steady_clock::now();
        v.evaluate_pose(step);
        for (auto _ : bench) {
            if (part != Part::DrawOnly) v.evaluate_pose(step++);
            if (!gpu_skin) {
                skin_linear(v.weights, v.skin, v.scene.mesh.positions, v.scene.mesh.normals, v.positions, v.normals);
                if (part == Part::NoDraw) {
                    benchmark::DoNotOptimize(v.positions.data());
                    continue;
                }
                v.renderer->set_vertices(v.positions, v.normals);
            }
            v.draw(gpu_skin);
        }
        // Wall-clock rate: Google Benchmark's rate counters divide by this thread's CPU time,
        // which leaves out the software renderer's own threads.
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        bench.counters["updates_per_s"] = double(bench.iterations()) / seconds;
        bench.counters["vertices"] = double(v.scene.mesh.vertex_count());
    }
    glfwDestroyWindow(window);
}

void BM_InteractiveUpdateGpuSkin(benchmark::State& s, const char* sample) { run(s, sample, true); }
void BM_InteractiveUpdateCpuSkin(benchmark::State& s, const char* sample) { run(s, sample, false); }
void BM_DrawOnly(benchmark::State& s, const char* sample) { run(s, sample, true, Part::DrawOnly); }
void BM_EvaluateAndCpuSkinOnly(benchmark::State& s, const char* sample) { run(s, sample, false, Part::NoDraw); }

}  // namespace

BENCHMARK_CAPTURE(BM_InteractiveUpdateGpuSkin, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_InteractiveUpdateGpuSkin, quadruped, "quadruped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_InteractiveUpdateCpuSkin, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_InteractiveUpdateCpuSkin, quadruped, "quadruped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_DrawOnly, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_EvaluateAndCpuSkinOnly, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
