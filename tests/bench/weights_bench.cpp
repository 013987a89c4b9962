// Automatic weights: the makehuman body subdivided once with OpenMesh's Catmull-Clark
// (about 53,500 vertices) with its 163-bone skeleton (Blender 3.4 takes 8.9 s on this machine;
// goal under 1 s), the biped rig's own deform joints on that mesh, and the bundled samples.
#include "core/io/mesh_load.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/skin/heat_weights.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skin_weights.h"
#include "core/skin/weights_files.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <benchmark/benchmark.h>

#include <filesystem>

using namespace rs;

namespace {

const std::string kShared = RIGSTUDIO_SHARED_ASSETS;

// The quad mesh subdivided once, then fanned into triangles, as one rs::Mesh.
Mesh subdivided_makehuman() {
    using Poly = OpenMesh::PolyMesh_ArrayKernelT<>;
    Poly poly;
    OpenMesh::IO::read_mesh(poly, kShared + "/makehuman_body.obj");
    OpenMesh::Subdivider::Uniform::CatmullClarkT<Poly> subdivide;
    subdivide.attach(poly);
    subdivide(1);
    subdivide.detach();
    Mesh mesh;
    for (auto v : poly.vertices()) {
        const auto p = poly.point(v);
        mesh.positions.emplace_back(p[0], p[1], p[2]);
    }
    for (auto f : poly.faces()) {
        std::vector<uint32_t> ring;
        for (auto v : poly.fv_range(f)) ring.push_back(uint32_t(v.idx()));
        for (size_t i = 1; i + 1 < ring.size(); ++i) mesh.indices.insert(mesh.indices.end(), {ring[0], ring[i], ring[i + 1]});
    }
    compute_normals(mesh);
    return mesh;
}

void run(benchmark::State& state, const Mesh& mesh, const std::vector<Bone>& bones, int threads) {
    WeightOptions options;
    options.threads = threads;
    for (auto _ : state) {
        SkinWeights w = compute_skin_weights(mesh, bones, options);
        benchmark::DoNotOptimize(w.weights.data());
    }
    state.counters["vertices"] = double(mesh.vertex_count());
    state.counters["bones"] = double(bones.size());
}

void BM_WeightsMakehumanSubdivided163Bones(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) return state.SkipWithError("../shared/assets is absent");
    static const Mesh mesh = subdivided_makehuman();
    static const std::vector<Bone> bones = load_skeleton_bones(kShared + "/makehuman_body.skel.json");
    run(state, mesh, bones, int(state.range(0)));
}

void BM_WeightsMakehumanSubdividedBipedRig(benchmark::State& state) {
    if (!std::filesystem::exists(kShared + "/makehuman_body.obj")) return state.SkipWithError("../shared/assets is absent");
    static const Mesh mesh = subdivided_makehuman();
    // The biped template placed on the (decimetre) body, and the rig's deform joints.
    static const std::vector<Bone> bones = [] {
        Scene scene = open_scene(kShared + "/makehuman_body.obj", OpenOptions{std::string("biped"), std::nullopt, ""});
        return skeleton_bones(build_scene_rig(scene).result.rig.skeleton);
    }();
    run(state, mesh, bones, 2);
}

void BM_WeightsBundledSample(benchmark::State& state, const char* sample) {
    static std::map<std::string, std::pair<Mesh, std::vector<Bone>>> cache;
    auto& entry = cache[sample];
    if (entry.second.empty()) {
        Scene scene = open_scene(bundled_sample(sample));
        entry = {scene.mesh, skeleton_bones(build_scene_rig(scene).result.rig.skeleton)};
    }
    run(state, entry.first, entry.second, 2);
}

}  // namespace

BENCHMARK(BM_WeightsMakehumanSubdivided163Bones)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WeightsMakehumanSubdividedBipedRig)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_WeightsBundledSample, biped, "biped")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_WeightsBundledSample, quadruped, "quadruped")->Unit(benchmark::kMillisecond)->Iterations(5);
