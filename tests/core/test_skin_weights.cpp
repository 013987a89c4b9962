// Automatic skin weights (bone heat, core/skin/heat_weights.cpp) and its parts: the robust
// cotangent Laplacian, the triangle BVH, bone distances and re-aimed bones, pruning. Small
// meshes with exact answers, the hard cases (separate pieces, a shell over a body, a
// non-manifold fin, unwelded duplicates, degenerate triangles, loose vertices, huge and tiny
// scales), the bundled samples with the bones of their own rig (invariants and left-right
// symmetry), and the 14 shared characters with the artist's weights: mean L1 (4 influences) is
// asserted below Blender 3.4's exact figure on the same bones (NAME.skel.json, registered onto
// its mesh: test::registered_skeleton) on each of them. The figures are printed. Timings are in
// tests/bench/weights_bench.cpp; the leave-one-out choice of the constants, the symmetry and
// the bone treatments in test_weights_loo.cpp and test_weight_treatments.cpp.
#include "core/geom/bvh.h"
#include "core/geom/ray.h"
#include "core/io/mesh_load.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/skin/bone_distance.h"
#include "core/skin/cotan_laplacian.h"
#include "core/skin/heat_weights.h"
#include "core/skin/prune_weights.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skin_weights.h"
#include "core/skin/weights_files.h"
#include "support/test_support.h"
#include "support/weight_meshes.h"
#include "support/weight_references.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

using namespace rs;
using rs::test::bone;
using rs::test::box;
using rs::test::fine_box;
using rs::test::merged;
using rs::test::unwelded;
using rs::test::weight_of;

namespace {

// ---- meshes and bones ------------------------------------------------------------------------

// An upright "limb": a tall fine box with two bones along its axis (a knee in the middle).
struct Limb {
    Mesh mesh = fine_box({0.1f, 0.5f, 0.1f}, 8, {0.0f, 0.5f, 0.0f});
    std::vector<Bone> bones = {bone("upper", {0, 1, 0}, {0, 0.5f, 0}), bone("lower", {0, 0.5f, 0}, {0, 0, 0})};
};

// ---- weight helpers --------------------------------------------------------------------------

// The invariants every result must hold: one row per vertex, finite non-negative weights
// summing to 1 (|sum - 1| < 1e-5), sorted, at most `slots` nonzero, only deform bones.
void expect_valid(const SkinWeights& w, size_t vertices, int slots, const std::vector<Bone>& bones) {
    ASSERT_EQ(w.slots, slots);
    ASSERT_EQ(w.vertex_count(), vertices);
    ASSERT_EQ(w.bones.size(), w.weights.size());
    size_t bad = 0;
    for (size_t v = 0; v < vertices; ++v) {
        double sum = 0.0;
        for (int s = 0; s < slots; ++s) {
            const float x = w.weights[v * size_t(slots) + size_t(s)];
            const uint16_t b = w.bones[v * size_t(slots) + size_t(s)];
            bool ok = std::isfinite(x) && x >= 0.0f && b < bones.size();
            if (ok && x > 0.0f) ok = bones[b].deform;
            if (ok && s > 0) ok = x <= w.weights[v * size_t(slots) + size_t(s) - 1];
            if (!ok && bad < 5) ADD_FAILURE() << "vertex " << v << " slot " << s << ": bone " << b << ", weight " << x;
            bad += !ok;
            sum += x;
        }
        bad += std::abs(sum - 1.0) >= 1e-5;
    }
    EXPECT_EQ(bad, 0u) << "vertices breaking an invariant";
}

SkinWeights weights(const Mesh& m, const std::vector<Bone>& bones, WeightReport* report = nullptr, int influences = 4) {
    WeightOptions o;
    o.max_influences = influences;
    return compute_skin_weights(m, bones, o, report);
}

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The bundled sample with the deform bones of its own rig (each joint to its aimed child).
struct Sample {
    Scene scene;
    std::vector<Bone> bones;
};
Sample sample(const std::string& name) {
    Sample s;
    OpenOptions bounds_only;
    bounds_only.fit = false;  // the weights tests were written against the bounds placement
    s.scene = open_scene(bundled_sample(name), bounds_only);
    s.bones = skeleton_bones(build_scene_rig(s.scene).result.rig.skeleton);
    return s;
}

// Vertex v -> the vertex at its mirror position (-x, y, z), or -1; positions are matched on a
// grid of 1e-5 of the size.
std::vector<int> mirror_vertices(const Mesh& m) {
    const float q = 1e-5f * glm::length(compute_bounds(m).size());
    auto key = [q](glm::vec3 p) { return std::make_tuple(std::lround(p.x / q), std::lround(p.y / q), std::lround(p.z / q)); };
    std::map<std::tuple<long, long, long>, int> at;
    for (size_t v = 0; v < m.positions.size(); ++v) at.emplace(key(m.positions[v]), int(v));
    std::vector<int> out(m.positions.size(), -1);
    for (size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec3 p = m.positions[v];
        auto it = at.find(key({-p.x, p.y, p.z}));
        if (it != at.end()) out[v] = it->second;
    }
    return out;
}

int mirror_bone(const std::vector<Bone>& bones, int b) {
    std::string n = bones[size_t(b)].name;
    if (n.rfind("L_", 0) == 0) n[0] = 'R';
    else if (n.rfind("R_", 0) == 0) n[0] = 'L';
    for (size_t i = 0; i < bones.size(); ++i)
        if (bones[i].name == n) return int(i);
    return -1;
}

// The makehuman body as quads, subdivided `levels` times by Catmull-Clark, triangulated.
Mesh makehuman(const std::string& path, int levels) {
    using Poly = OpenMesh::PolyMesh_ArrayKernelT<>;
    Poly poly;
    EXPECT_TRUE(OpenMesh::IO::read_mesh(poly, path));
    if (levels > 0) {
        OpenMesh::Subdivider::Uniform::CatmullClarkT<Poly> cc;
        cc.attach(poly);
        cc(size_t(levels));
        cc.detach();
    }
    Mesh m;
    for (auto v : poly.vertices()) {
        const auto p = poly.point(v);
        m.positions.emplace_back(p[0], p[1], p[2]);
    }
    for (auto f : poly.faces()) {
        std::vector<uint32_t> c;
        for (auto v : poly.fv_range(f)) c.push_back(uint32_t(v.idx()));
        for (size_t k = 1; k + 1 < c.size(); ++k) m.indices.insert(m.indices.end(), {c[0], c[k], c[k + 1]});
    }
    return m;
}

}  // namespace

// ---- pruning ---------------------------------------------------------------------------------

TEST(SkinWeights, PruneKeepsTheLargestRenormalisedAndSorted) {
    uint16_t b[4];
    float w[4];
    prune_and_normalize({{3, 0.1f}, {1, 0.4f}, {7, 0.2f}, {2, 0.3f}, {5, 0.05f}}, 4, b, w);
    // 0.05 is dropped by the top 4; the rest (sum 1.0) keep their values.
    EXPECT_EQ(b[0], 1); EXPECT_EQ(b[1], 2); EXPECT_EQ(b[2], 7); EXPECT_EQ(b[3], 3);
    EXPECT_NEAR(w[0], 0.4f / 1.0f, 1e-6f); EXPECT_NEAR(w[1], 0.3f, 1e-6f); EXPECT_NEAR(w[2], 0.2f, 1e-6f); EXPECT_NEAR(w[3], 0.1f, 1e-6f);
    // Tiny weights (< 1% of the total) go; the others renormalise.
    prune_and_normalize({{0, 0.6f}, {1, 0.3f}, {2, 0.005f}}, 4, b, w);
    EXPECT_EQ(b[0], 0); EXPECT_EQ(b[1], 1); EXPECT_EQ(w[2], 0.0f); EXPECT_EQ(b[2], 0);
    EXPECT_NEAR(w[0], 0.6f / 0.9f, 1e-6f);
    EXPECT_NEAR(w[1], 0.3f / 0.9f, 1e-6f);
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0f, 1e-6f);
}

TEST(SkinWeights, PruneBreaksTiesByBoneAndSurvivesBadInput) {
    uint16_t b[8];
    float w[8];
    prune_and_normalize({{9, 0.25f}, {4, 0.25f}, {6, 0.25f}, {2, 0.25f}, {3, 0.25f}}, 4, b, w);
    EXPECT_EQ(b[0], 2); EXPECT_EQ(b[1], 3); EXPECT_EQ(b[2], 4); EXPECT_EQ(b[3], 6);  // 9 loses the tie
    EXPECT_NEAR(w[3], 0.25f, 1e-6f);
    prune_and_normalize({{1, std::nanf("")}, {2, -3.0f}, {5, 0.5f}, {5, 0.5f}}, 8, b, w);  // NaN, negative, duplicate
    EXPECT_EQ(b[0], 5); EXPECT_EQ(w[0], 1.0f); EXPECT_EQ(w[1], 0.0f);
    prune_and_normalize({{0, 0.6f}, {5, 0.2f}, {3, 0.2f}}, 2, b, w);  // a tie across the cut goes whole
    EXPECT_EQ(b[0], 0); EXPECT_EQ(w[0], 1.0f); EXPECT_EQ(w[1], 0.0f);
    prune_and_normalize({{0, 0.6f}, {5, 0.2f}, {3, 0.17f}}, 2, b, w);  // no tie: the larger stays
    EXPECT_EQ(b[1], 5); EXPECT_NEAR(w[1], 0.25f, 1e-6f);
    prune_and_normalize({{6, 0.0f}}, 8, b, w);  // nothing positive: the listed bone takes all
    EXPECT_EQ(b[0], 6); EXPECT_EQ(w[0], 1.0f);
}

// ---- the Laplacian ---------------------------------------------------------------------------

TEST(SkinWeights, CotanLaplacianOfAGridIsTheTextbookOne) {
    // A 4 x 4 grid of unit squares, each split along a diagonal: axis edges weigh
    // (cot 45 + cot 45) / 2 = 1, diagonals (cot 90 + cot 90) / 2 = 0; interior mass = 6 * 1/6.
    std::vector<glm::vec3> p;
    std::vector<uint32_t> t;
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 4; ++i) p.emplace_back(float(i), float(j), 0.0f);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const uint32_t a = uint32_t(j * 5 + i), b = a + 1, c = a + 6, d = a + 5;
            t.insert(t.end(), {a, b, c, a, c, d});
        }
    const CotanLaplacian lap = cotan_laplacian(p, t);
    const int v = 12;  // the centre
    EXPECT_NEAR(lap.L.coeff(v, v), -4.0, 1e-9);
    for (int n : {11, 13, 7, 17}) EXPECT_NEAR(lap.L.coeff(v, n), 1.0, 1e-9);
    for (int n : {6, 18}) EXPECT_NEAR(lap.L.coeff(v, n), 0.0, 1e-9);
    EXPECT_NEAR(lap.mass[v], 1.0, 1e-9);
    EXPECT_NEAR(lap.mass.sum(), 16.0, 1e-9);
    EXPECT_EQ(lap.boundary_edges, 16u);
    EXPECT_EQ(lap.nonmanifold_edges, 0u);
    EXPECT_EQ(lap.mollify_delta, 0.0);
    EXPECT_NEAR(Eigen::VectorXd(lap.L * Eigen::VectorXd::Ones(25)).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(SkinWeights, CotanLaplacianFlipsObtuseEdgesAndSurvivesFinsAndSlivers) {
    // Two flat triangles meeting along a long edge 0-1 with 169-degree opposite angles: the
    // plain cotan weight of 0-1 is about -9.9; intrinsic Delaunay flips it to the short 2-3.
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.5f, 0.1f, 0}, {0.5f, -0.1f, 0}, {0.5f, 0, 1}, {2, 2, 2}};
    const CotanLaplacian flat = cotan_laplacian(p, std::vector<uint32_t>{0, 1, 2, 1, 0, 3});
    EXPECT_GE(flat.flips, 1u);
    EXPECT_NEAR(flat.L.coeff(0, 1), 0.0, 1e-9);
    EXPECT_GT(flat.L.coeff(2, 3), 1.0);
    EXPECT_NEAR(flat.mass.sum(), 0.1, 1e-7);  // area kept
    // A fin: three triangles on edge 0-1 (non-manifold), plus a zero-area sliver 0-1-5' on it.
    std::vector<glm::vec3> q = p;
    q.push_back({0.25f, 0.0f, 0.0f});  // 6: on the edge 0-1
    const CotanLaplacian fin = cotan_laplacian(q, std::vector<uint32_t>{0, 1, 2, 1, 0, 3, 0, 1, 4, 0, 6, 1});
    EXPECT_EQ(fin.nonmanifold_edges, 1u);
    EXPECT_GT(fin.mollify_delta, 0.0);
    for (int k = 0; k < fin.L.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(fin.L, k); it; ++it) {
            EXPECT_TRUE(std::isfinite(it.value()));
            if (it.row() != it.col()) {
                EXPECT_GE(it.value(), 0.0) << it.row() << " " << it.col();
            }
        }
    EXPECT_NEAR(Eigen::VectorXd(fin.L * Eigen::VectorXd::Ones(7)).cwiseAbs().maxCoeff(), 0.0, 1e-9);
    EXPECT_EQ(fin.mass[5], 0.0);  // in no triangle
    EXPECT_LT(fin.L.coeff(4, 4), 0.0);  // the fin's tip is coupled to the rest, not cut off
}

// ---- the BVH and bone distances --------------------------------------------------------------

TEST(SkinWeights, BvhAgreesWithBruteForceRays) {
    // 300 random triangles in the unit cube, 2000 random segments: the first crossing and the
    // blocked answer match a brute-force ray test (core/geom/ray.h) of every triangle.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Mesh soup;
    for (int f = 0; f < 300; ++f) {
        const glm::vec3 c(u(rng), u(rng), u(rng));
        for (int k = 0; k < 3; ++k) {
            soup.indices.push_back(uint32_t(soup.positions.size()));
            soup.positions.push_back(c + 0.1f * glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f));
        }
    }
    const TriangleBvh bvh(soup.positions, soup.indices);
    EXPECT_EQ(bvh.triangle_count(), 300u);
    int blocked = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        const float len = glm::length(b - a);
        const std::vector<float> hits = ray_hits(soup, {a, (b - a) / len});
        const bool brute = !hits.empty() && hits.front() < len;
        ASSERT_EQ(bvh.segment_blocked(a, b, 0.0f, 1.0f), brute) << i;
        const float t = bvh.first_hit(a, b, 0.0f, 1.0f);
        if (brute) {
            EXPECT_NEAR(t * len, hits.front(), 1e-4f) << i;
        } else {
            EXPECT_EQ(t, 1.0f);
        }
        blocked += brute;
    }
    EXPECT_GT(blocked, 200);  // the test means something
    EXPECT_LT(blocked, 1800);
    EXPECT_FALSE(TriangleBvh().segment_blocked({0, 0, 0}, {1, 1, 1}, 0.0f, 1.0f));
}

TEST(SkinWeights, PointSegmentDistanceAndSkippedVertex) {
    const SegmentPoint s = point_segment_distance({1, 2, 0}, {0, 0, 0}, {0, 4, 0});
    EXPECT_FLOAT_EQ(s.distance, 1.0f);
    EXPECT_FLOAT_EQ(s.t, 0.5f);
    EXPECT_FLOAT_EQ(point_segment_distance({0, -3, 4}, {0, 0, 0}, {0, 4, 0}).distance, 5.0f);  // past the head
    EXPECT_FLOAT_EQ(point_segment_distance({3, 4, 0}, {0, 0, 0}, {0, 0, 0}).distance, 5.0f);   // zero length
    // A ray leaving a box corner inwards crosses the corner's own triangles only at t = 0;
    // with the corner skipped it reaches the centre unblocked, and beyond it hits the far side.
    const Mesh m = box(glm::vec3(1.0f));
    const TriangleBvh bvh(m.positions, m.indices);
    EXPECT_FALSE(bvh.segment_blocked(m.positions[0], {0, 0, 0}, 0.0f, 1.0f, 0));
    EXPECT_TRUE(bvh.segment_blocked(m.positions[0], 2.0f * -m.positions[0], 0.0f, 1.0f, 0));
}

TEST(SkinWeights, ALeafBonePointingOutOfTheMeshIsReAimedThroughIt) {
    // A shin whose guessed tail points out sideways: its source segment turns down the limb
    // (keeping its head, at most 90% of the run to the surface); the thigh is left alone.
    Limb limb;
    limb.bones[1].tail = {0.8f, 0.3f, 0.0f};
    const TriangleBvh bvh(limb.mesh.positions, limb.mesh.indices);
    const std::vector<Bone> s = source_bones(limb.bones, bvh, InsideMesh(limb.mesh));
    EXPECT_EQ(s[0].tail, limb.bones[0].tail);
    EXPECT_EQ(s[1].head, limb.bones[1].head);
    const glm::vec3 d = s[1].tail - s[1].head;
    EXPECT_GT(glm::dot(glm::normalize(d), glm::vec3(0, -1, 0)), 0.95f);
    EXPECT_NEAR(glm::length(d), 0.45f, 0.03f);  // 90% of the 0.5 down to the bottom face
    EXPECT_GT(s[1].tail.x, 0.0f);  // leaning to where it pointed, still inside
    EXPECT_LT(s[1].tail.x, 0.1f);
    // Weighted, the bottom of the limb follows the shin.
    const SkinWeights w = weights(limb.mesh, limb.bones);
    for (size_t v = 0; v < limb.mesh.vertex_count(); ++v)
        if (limb.mesh.positions[v].y < 0.2f) {
            EXPECT_GT(weight_of(w, v, 1), 0.99f) << v;
        }
}

TEST(SkinWeights, ABoneAimedAtOneOfItsChildrenAlsoReachesTheOthers) {
    // A head aimed at its right ear (as Blender's importer aims a bone with several children at
    // one of them): branches add the segments to the left ear's head and to the jaw's, which
    // start in the head's flesh, owned by the head; never to the tail hung far off, nearer the
    // neck, and the neck's child at its tail gets nothing.
    std::vector<Bone> bones = {bone("neck", {0, 0, 0}, {0, 1, 0}), bone("head", {0, 1, 0}, {-0.5f, 2, 0}),
                               bone("ear.R", {-0.5f, 2, 0}, {-0.6f, 2.5f, 0}), bone("ear.L", {0.5f, 2, 0}, {0.6f, 2.5f, 0}),
                               bone("jaw", {0, 1.3f, 0.3f}, {0, 1.2f, 0.6f}), bone("tail", {0, 0.2f, -1}, {0, 0, -1.5f})};
    bones[1].parent = 0, bones[2].parent = 1, bones[3].parent = 1, bones[4].parent = 1, bones[5].parent = 1;
    const SourceSegments off = source_segments(bones, Branches::Off);
    EXPECT_EQ(off.segments.size(), bones.size());
    std::vector<BoneTreatment> treated;
    const SourceSegments branched = source_segments(bones, Branches::Nearest, &treated);
    ASSERT_EQ(branched.segments.size(), bones.size() + 2);  // ear.L and the jaw
    ASSERT_EQ(treated.size(), 2u);  // the report names the bone and its branches
    EXPECT_EQ(treated[0].bone, "head");
    EXPECT_EQ(treated[0].treatment, "heats also through a branch to ear.L's head");
    EXPECT_EQ(treated[1].treatment, "heats also through a branch to jaw's head");
    EXPECT_EQ(branched.owner[bones.size()], 1);
    EXPECT_EQ(branched.owner[bones.size() + 1], 1);
    EXPECT_EQ(branched.segments[bones.size()].head, bones[1].head);
    EXPECT_EQ(branched.segments[bones.size()].tail, bones[3].head);
    EXPECT_EQ(branched.segments[bones.size() + 1].tail, bones[4].head);
    // A vertex tied between two segments of one bone is that bone's alone.
    std::vector<VertexSources> v(1);
    v[0].count = 3, v[0].bones = {6, 1, 3, 0};
    segments_to_bones(v, branched.owner);
    EXPECT_EQ(v[0].count, 2);
    EXPECT_EQ(v[0].bones[0], 1);
    EXPECT_EQ(v[0].bones[1], 3);
}

// ---- exact answers on small meshes -----------------------------------------------------------

TEST(SkinWeights, TwoSeparateBoxesEachTakeTheirOwnBone) {
    const Mesh m = merged(fine_box({0.2f, 0.5f, 0.2f}, 4, {-1, 0, 0}), fine_box({0.2f, 0.5f, 0.2f}, 4, {1, 0, 0}));
    const std::vector<Bone> bones = {bone("left", {-1, -0.4f, 0}, {-1, 0.4f, 0}), bone("right", {1, -0.4f, 0}, {1, 0.4f, 0})};
    WeightReport report;
    const SkinWeights w = weights(m, bones, &report);
    expect_valid(w, m.vertex_count(), 4, bones);
    ASSERT_EQ(report.pieces.size(), 2u);
    for (const PieceReport& p : report.pieces) {
        EXPECT_EQ(p.method, "heat");
        EXPECT_EQ(p.reason, "");
        EXPECT_EQ(p.vertices, m.vertex_count() / 2);
    }
    for (size_t v = 0; v < m.vertex_count(); ++v) EXPECT_FLOAT_EQ(weight_of(w, v, m.positions[v].x < 0 ? 0 : 1), 1.0f) << v;
}

// A pad beside the thigh just above the knee, a separate piece: the heat gives the shin part of
// it (0.21 at its lower end, 0.13 of its weight in all), and it is bound wholly to the thigh
// (WeightParams::rigid_share), while the limb itself, one piece across the knee, stays blended.
TEST(SkinWeights, ASeparatePieceMostlyOnOneBoneMovesWhollyWithIt) {
    const Limb limb;
    const Mesh m = merged(limb.mesh, fine_box({0.03f, 0.12f, 0.03f}, 4, {0.16f, 0.7f, 0.0f}));
    const auto pad_upper = [&](const SkinWeights& w, float& least) {
        least = 1.0f;
        for (size_t v = limb.mesh.vertex_count(); v < m.vertex_count(); ++v) least = std::min(least, weight_of(w, v, 0));
    };
    WeightOptions o;
    o.params.rigid_share = 0.0f;
    const SkinWeights blended = compute_skin_weights(m, limb.bones, o);
    float least_blended, least_rigid;
    pad_upper(blended, least_blended);
    EXPECT_LT(least_blended, 0.9f);  // the heat alone blends the pad's lower end
    WeightReport report;
    const SkinWeights w = weights(m, limb.bones, &report);
    expect_valid(w, m.vertex_count(), 4, limb.bones);
    pad_upper(w, least_rigid);
    EXPECT_FLOAT_EQ(least_rigid, 1.0f);
    ASSERT_EQ(report.pieces.size(), 2u);
    EXPECT_EQ(report.pieces[0].moves_with, "");
    EXPECT_EQ(report.pieces[1].moves_with, "upper");
    for (size_t v = 0; v < limb.mesh.vertex_count(); ++v)
        if (std::abs(limb.mesh.positions[v].y - 0.5f) < 1e-4f) {
            EXPECT_NEAR(weight_of(w, v, 0), 0.5f, 0.1f);
        }
}

TEST(SkinWeights, ALimbBlendsAtTheKneeOnly) {
    const Limb limb;
    const SkinWeights w = weights(limb.mesh, limb.bones);
    expect_valid(w, limb.mesh.vertex_count(), 4, limb.bones);
    for (size_t v = 0; v < limb.mesh.vertex_count(); ++v) {
        const float y = limb.mesh.positions[v].y, upper = weight_of(w, v, 0);
        if (y > 0.8f) {
            EXPECT_GT(upper, 0.99f) << y;
        } else if (y < 0.2f) {
            EXPECT_LT(upper, 0.01f) << y;
        } else if (std::abs(y - 0.5f) < 1e-4f) {
            EXPECT_NEAR(upper, 0.5f, 0.1f) << y;  // the knee shares
        }
    }
}

TEST(SkinWeights, OnlyDeformBonesGetWeightAndNoneIsAnError) {
    Limb limb;
    limb.bones.push_back(bone("helper", {0, 0.1f, 0}, {0, 0.9f, 0}, false));  // nearest to all, not deform
    const SkinWeights w = weights(limb.mesh, limb.bones, nullptr, 8);
    expect_valid(w, limb.mesh.vertex_count(), 8, limb.bones);
    for (size_t v = 0; v < limb.mesh.vertex_count(); ++v) EXPECT_EQ(weight_of(w, v, 2), 0.0f);
    for (Bone& b : limb.bones) b.deform = false;
    EXPECT_THROW(weights(limb.mesh, limb.bones), std::invalid_argument);
}

TEST(SkinWeights, EmptyLooseAndBadMeshes) {
    const std::vector<Bone> bones = {bone("a", {0, 0, 0}, {0, 1, 0}), bone("b", {0, 1, 0}, {0, 2, 0})};
    EXPECT_EQ(weights(Mesh(), bones).vertex_count(), 0u);
    Mesh loose;  // points only: all by proximity, the far one shared by distance
    loose.positions = {{0.1f, 0.2f, 0.0f}, {0.0f, 3.0f, 0.0f}};
    WeightReport report;
    const SkinWeights w = weights(loose, bones, &report);
    expect_valid(w, 2, 4, bones);
    EXPECT_FLOAT_EQ(weight_of(w, 0, 0), 1.0f);  // 0.1 from a, 0.81 from b: b's (0.1/0.81)^4 is pruned
    EXPECT_NEAR(weight_of(w, 1, 1), 1.0f / (1.0f + 1.0f / 16.0f), 1e-6f);  // 1 from b, 2 from a: 1 : (1/2)^4
    ASSERT_EQ(report.pieces.size(), 1u);
    EXPECT_EQ(report.pieces[0].method, "proximity");
    Mesh bad = box(glm::vec3(1.0f));
    bad.positions[3].y = std::nanf("");
    EXPECT_THROW(weights(bad, bones), std::invalid_argument);
    bad = box(glm::vec3(1.0f));
    bad.indices[5] = 8;
    EXPECT_THROW(weights(bad, bones), std::invalid_argument);
}

// ---- the hard cases --------------------------------------------------------------------------

TEST(SkinWeights, UnweldedDuplicatesGetTheWeightsOfTheWeldedMesh) {
    const Limb limb;
    const Mesh soup = unwelded(limb.mesh);  // six copies of most positions
    WeightReport report;
    const SkinWeights welded = weights(limb.mesh, limb.bones), split = weights(soup, limb.bones, &report);
    expect_valid(split, soup.vertex_count(), 4, limb.bones);
    ASSERT_EQ(report.pieces.size(), 1u);  // welded back into one piece
    EXPECT_EQ(report.pieces[0].vertices, soup.vertex_count());
    EXPECT_EQ(report.pieces[0].method, "heat");
    for (size_t i = 0; i < soup.indices.size(); ++i)
        for (int b = 0; b < 2; ++b)
            EXPECT_NEAR(weight_of(split, i, b), weight_of(welded, limb.mesh.indices[i], b), 1e-5f);
}

TEST(SkinWeights, NonManifoldFinDegenerateTrianglesAndLooseVerticesDoNotBreakIt) {
    Limb limb;
    Mesh& m = limb.mesh;
    const size_t base = m.vertex_count();
    // A fin: two triangles sharing an edge of the box's side (that edge now has 4 triangles).
    uint32_t e0 = 0, e1 = 0;
    for (size_t f = 0; f + 2 < m.indices.size(); f += 3)
        if (m.positions[m.indices[f]].x > 0.099f && m.positions[m.indices[f + 1]].x > 0.099f) {
            e0 = m.indices[f], e1 = m.indices[f + 1];
            break;
        }
    m.positions.push_back(0.5f * (m.positions[e0] + m.positions[e1]) + glm::vec3(0.3f, 0, 0));
    m.positions.push_back(0.5f * (m.positions[e0] + m.positions[e1]) + glm::vec3(0.3f, 0.05f, 0));
    m.indices.insert(m.indices.end(), {e0, e1, uint32_t(base), e1, e0, uint32_t(base + 1)});
    // A zero-area triangle (three collinear points on the box), one with a repeated vertex,
    // and a vertex no triangle uses.
    m.positions.push_back(0.5f * (m.positions[0] + m.positions[1]));
    m.indices.insert(m.indices.end(), {0, 1, uint32_t(base + 2), 2, 2, 3});
    m.positions.push_back({0.0f, 0.95f, 0.0f});
    WeightReport report;
    for (int influences : {4, 8}) {
        const SkinWeights w = weights(m, limb.bones, &report, influences);
        expect_valid(w, m.vertex_count(), influences, limb.bones);
        EXPECT_GT(weight_of(w, base + 3, 0), 0.99f);  // the loose vertex, by the upper bone
    }
    ASSERT_EQ(report.pieces.size(), 2u);
    EXPECT_EQ(report.pieces[0].method, "heat");
    EXPECT_EQ(report.pieces[0].vertices, base + 3);  // the fin and the sliver are part of the box
    EXPECT_EQ(report.pieces[1].method, "proximity");
    EXPECT_EQ(report.pieces[1].reason, "vertices in no triangle");
    EXPECT_EQ(report.pieces[1].vertices, 1u);
}

TEST(SkinWeights, AShellOverABodyIsWeightedThroughItsOwnSurface) {
    // Clothes: a closed shell around a closed body, both around one bone of two. Every ray from
    // the shell to a bone crosses the body, so the shell is tested against itself alone.
    const Mesh m = merged(fine_box({0.2f, 0.5f, 0.2f}, 6, {0, 0.5f, 0}), fine_box({0.3f, 0.6f, 0.3f}, 6, {0, 0.5f, 0}));
    const std::vector<Bone> bones = {bone("upper", {0, 0.9f, 0}, {0, 0.5f, 0}), bone("lower", {0, 0.5f, 0}, {0, 0.1f, 0})};
    WeightReport report;
    const SkinWeights w = weights(m, bones, &report);
    expect_valid(w, m.vertex_count(), 4, bones);
    ASSERT_EQ(report.pieces.size(), 2u);
    EXPECT_EQ(report.pieces[0].reason, "");
    EXPECT_EQ(report.pieces[1].method, "heat");
    EXPECT_NE(report.pieces[1].reason.find("this piece alone"), std::string::npos) << report.pieces[1].reason;
    for (size_t v = 0; v < m.vertex_count(); ++v) {
        const float y = m.positions[v].y;
        if (y > 0.8f) {
            EXPECT_GT(weight_of(w, v, 0), 0.9f) << v;
        } else if (y < 0.2f) {
            EXPECT_GT(weight_of(w, v, 1), 0.9f) << v;
        }
    }
}

TEST(SkinWeights, HugeAndTinyScalesGiveTheSameWeights) {
    const Sample s = sample("biped");
    const SkinWeights ref = weights(s.scene.mesh, s.bones);
    for (float scale : {1000.0f, 0.001f}) {
        Mesh m = s.scene.mesh;
        for (glm::vec3& p : m.positions) p *= scale;
        std::vector<Bone> bones = s.bones;
        for (Bone& b : bones) b.head *= scale, b.tail *= scale;
        const SkinWeights w = weights(m, bones);
        expect_valid(w, m.vertex_count(), 4, bones);
        double worst = 0.0;
        for (size_t v = 0; v < m.vertex_count(); ++v)
            for (int k = 0; k < 4; ++k) {
                const int b = ref.bones[v * 4 + size_t(k)];
                worst = std::max(worst, double(std::abs(weight_of(w, v, b) - weight_of(ref, v, b))));
            }
        EXPECT_LT(worst, 1e-4) << "scale " << scale;
    }
}

// ---- the bundled samples ---------------------------------------------------------------------

TEST(SkinWeights, BundledSamplesAreValidAndSymmetric) {
    for (const char* name : {"biped", "quadruped"}) {
        SCOPED_TRACE(name);
        const Sample s = sample(name);
        const Mesh& m = s.scene.mesh;
        size_t deform = 0;
        for (const Bone& b : s.bones) deform += b.deform;
        ASSERT_GT(deform, 10u);
        for (int influences : {4, 8}) {
            WeightReport report;
            const auto t0 = std::chrono::steady_clock::now();
            const SkinWeights w = weights(m, s.bones, &report, influences);
            std::cout << name << " (" << m.vertex_count() << " vertices, " << deform << " deform bones, " << influences
                      << " influences): " << ms_since(t0) << " ms\n";
            expect_valid(w, m.vertex_count(), influences, s.bones);
            ASSERT_EQ(report.pieces.size(), 1u);
            EXPECT_EQ(report.pieces[0].method, "heat");
            // Weight of bone b at v equals that of b's mirror at v's mirror.
            const std::vector<int> mirror = mirror_vertices(m);
            size_t matched = 0;
            double worst = 0.0;
            for (size_t v = 0; v < m.vertex_count(); ++v) {
                if (mirror[v] < 0) continue;
                ++matched;
                for (int k = 0; k < influences; ++k) {
                    const int b = w.bones[v * size_t(influences) + size_t(k)], mb = mirror_bone(s.bones, b);
                    ASSERT_GE(mb, 0) << s.bones[size_t(b)].name;
                    const double d = std::abs(weight_of(w, v, b) - weight_of(w, size_t(mirror[v]), mb));
                    if (d > 1e-3 && d > worst)
                        ADD_FAILURE() << "vertex " << v << " " << s.bones[size_t(b)].name << " " << weight_of(w, v, b) << ", mirror "
                                      << weight_of(w, size_t(mirror[v]), mb);
                    worst = std::max(worst, d);
                }
            }
            EXPECT_GT(matched, m.vertex_count() * 9 / 10);
            EXPECT_LT(worst, 1e-3);
        }
    }
}

TEST(SkinWeights, CancelStopsWithWeightsCancelled) {
    const Sample s = sample("biped");
    std::atomic<bool> cancel{true};
    WeightOptions o;
    o.cancel = &cancel;
    EXPECT_THROW(compute_skin_weights(s.scene.mesh, s.bones, o), WeightsCancelled);
    // Cancelled from the progress callback half way through the bones' solves.
    cancel = false;
    float last = -1.0f;
    bool monotone = true;
    o.progress = [&](float f) {
        monotone = monotone && f >= last;
        last = f;
        if (f > 0.5f) cancel = true;
    };
    EXPECT_THROW(compute_skin_weights(s.scene.mesh, s.bones, o), WeightsCancelled);
    EXPECT_TRUE(monotone);
    EXPECT_GT(last, 0.5f);
    EXPECT_LT(last, 1.0f);
    // Not cancelled: progress runs to 1.
    cancel = false;
    o.progress = [&](float f) { last = f; };
    compute_skin_weights(s.scene.mesh, s.bones, o);
    EXPECT_EQ(last, 1.0f);
}

// ---- the shared characters -------------------------------------------------------------------

// Blender 3.4.1's figures are exact (tests/support/weight_references.cpp): RigStudio's
// weights, 4 influences, are closer to the artist's than Blender's on every character.
TEST(SkinWeights, ArtistWeightsAreCloserThanBlenders) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    const std::vector<test::WeightCase> cases = test::load_weight_cases();
    ASSERT_EQ(cases.size(), 14u);
    for (const test::WeightCase& c : cases) {
        SCOPED_TRACE(c.name);
        ASSERT_EQ(c.artist.size(), c.mesh.vertex_count());  // one artist entry per mesh vertex, in order
        for (int influences : {4, 8}) {
            WeightReport report;
            const SkinWeights w = weights(c.mesh, c.bones, &report, influences);
            expect_valid(w, c.mesh.vertex_count(), influences, c.bones);
            const double l1 = mean_l1_distance(weights_by_name(c.bones, w), c.artist);
            std::cout << c.name << " (" << c.mesh.vertex_count() << " vertices, " << report.pieces.size() << " pieces, " << influences
                      << " influences): L1 to the artist " << l1 << " (Blender " << c.blender_l1 << ")\n";
            if (influences == 4) {
                EXPECT_LT(l1, c.blender_l1);
            }
            for (const PieceReport& p : report.pieces) EXPECT_EQ(p.method, "heat") << p.reason;
        }
    }
}

// The timing lives in tests/bench/weights_bench.cpp; here, the subdivided body's weights are valid.
TEST(SkinWeights, MakehumanSubdividedWeightsAreValid) {
    RS_REQUIRE_SHARED_ASSET(obj, "makehuman_body.obj");
    const std::vector<Bone> bones = load_skeleton_bones(test::shared_asset("makehuman_body.skel.json"));
    ASSERT_EQ(bones.size(), 163u);
    for (int levels : {0, 1}) {
        const Mesh m = makehuman(obj, levels);
        WeightReport report;
        const SkinWeights w = weights(m, bones, &report);
        expect_valid(w, m.vertex_count(), 4, bones);
        for (const PieceReport& p : report.pieces) EXPECT_EQ(p.method, "heat") << p.reason;
    }
}

// The score fails closed: an empty or short artist file used to score 0.0, a perfect match.
TEST(SkinWeights, MeanL1RefusesEmptyAndMismatchedReferences) {
    using Dense = std::vector<std::vector<std::pair<std::string, float>>>;
    const Dense ours = {{{"a", 1.0f}}, {{"a", 0.5f}, {"b", 0.5f}}, {{"b", 1.0f}}};
    EXPECT_THROW(mean_l1_distance(ours, Dense{}), std::invalid_argument);                 // empty
    EXPECT_THROW(mean_l1_distance(ours, Dense(ours.begin(), ours.end() - 1)), std::invalid_argument);  // short
    EXPECT_THROW(mean_l1_distance(ours, Dense(3)), std::invalid_argument);                // weights no vertex
    const Dense reference = {{{"a", 1.0f}}, {{"a", 1.0f}}, {}};  // the last vertex unweighted: left out
    EXPECT_NEAR(mean_l1_distance(ours, reference), (0.0 + 1.0) / 2.0, 1e-9);
}
