// Playback speed (issue #15: "playback holds the clip's fps on the bundled samples with GPU
// skinning"): one playback frame end to end as the viewport runs it, on a document holding a
// bundled sample built and bound: the clip advanced by one frame (the clip sampled into the
// pose, the rig evaluated, the skinning matrices made), the buffers synced, the onion skin's
// ghosts gathered (off, or 2 before and 2 after: the frames not yet cached evaluated), and a
// 1280x800 frame drawn with GPU skinning (x-ray mesh, bones and controls, the ghosts) into an
// off-screen framebuffer, then glFinish. The clip keys every control on 5 frames (smooth) over
// 1..120 at 24 fps. Run under Xvfb: xvfb-run -a build/tests/playback_bench.
#include "core/document/document.h"
#include "core/document/onion_skin.h"
#include "render/document_buffers.h"
#include "render/gl_context.h"
#include "render/offscreen.h"
#include "render/onion_drawing.h"

#include <GLFW/glfw3.h>
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>

using namespace rs;

namespace {

constexpr int kWidth = 1280, kHeight = 800;

// The sample built and bound, with a 120-frame clip keying every control on 5 frames.
bool animated_document(Document& doc, const char* sample) {
    if (!doc.open(bundled_sample(sample)) || !doc.build_rig()) return false;
    for (int i = 0; i < 6000 && doc.weights_job(); ++i) {
        doc.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!doc.weights() || !doc.add_clip("walk", 24, 1, 120)) return false;
    doc.set_key_interpolation(Interpolation::Smooth);
    const Rig& rig = *doc.rig();
    for (int k = 0; k < 5; ++k) {
        doc.set_frame(1.0f + 29.75f * float(k));
        RigPose pose = doc.pose();
        const float s = k % 2 ? 1.0f : -1.0f;
        for (ControlChannels& ch : pose.channels) ch.rotate = s * glm::vec3(4.0f, -6.0f, 8.0f);
        for (size_t a = 0; a < rig.attributes.size(); ++a)
            if (rig.attributes[a].unit == AttributeUnit::Degrees) pose.attributes[a] = s * 15.0f;
        doc.set_pose(pose, "key");
        doc.key_all();
    }
    doc.set_frame(1.0f);
    return true;
}

void run(benchmark::State& bench, const char* sample, bool onion_on) {
    GLFWwindow* window = create_gl_window(64, 64, "playback bench", false);
    {
        Document doc;
        if (!animated_document(doc, sample)) {
            bench.SkipWithError(("cannot build and key the " + std::string(sample) + ": " + doc.status()).c_str());
            glfwDestroyWindow(window);
            return;
        }
        SceneRenderer renderer;
        DocumentBuffers buffers;
        OffscreenTarget framebuffer(kWidth, kHeight);
        OnionSkin onion;
        OnionSettings settings;
        settings.on = onion_on;  // 2 before, 2 after, every frame
        Camera camera;
        camera.set_view(View::Persp);
        camera.frame(doc.scene().bounds);
        std::vector<GhostDraw> ghosts;
        size_t ghosts_drawn = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (auto _ : bench) {
            doc.step_frame(+1);  // what playback's advance does at the clip's rate: one frame on
            buffers.sync(doc, renderer);
            ghosts = ghost_draws(onion.ghosts(doc, settings), settings);
            ghosts_drawn += ghosts.size();
            DrawOptions o;
            o.rig = &*doc.rig();
            o.rig_state = &doc.rig_state();
            o.skin_matrices = &doc.skin_matrices();
            o.ghosts = &ghosts;
            o.show_widgets = false;
            renderer.draw(doc.widgets(), doc.scene().bounds, camera, kWidth, kHeight, o);
            glFinish();
        }
        // Wall-clock rate: the software renderer's own threads are outside this thread's CPU time.
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        bench.counters["frames_per_s"] = double(bench.iterations()) / seconds;
        bench.counters["ghosts"] = bench.iterations() ? double(ghosts_drawn) / double(bench.iterations()) : 0.0;
        bench.counters["vertices"] = double(doc.scene().mesh.vertex_count());
    }
    glfwDestroyWindow(window);
}

void BM_PlaybackFrame(benchmark::State& s, const char* sample) { run(s, sample, false); }
void BM_PlaybackFrameOnion2and2(benchmark::State& s, const char* sample) { run(s, sample, true); }

}  // namespace

BENCHMARK_CAPTURE(BM_PlaybackFrame, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PlaybackFrame, quadruped, "quadruped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PlaybackFrameOnion2and2, biped, "biped")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_PlaybackFrameOnion2and2, quadruped, "quadruped")->Unit(benchmark::kMillisecond)->UseRealTime();
