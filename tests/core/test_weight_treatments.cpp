// Bones that are not where the flesh is (core/skin/bone_distance.h: a root standing on the
// ground, a re-aimed leaf running into another bone's flesh), each treated and reported, and
// symmetry by construction (core/skin/mirror_weights.h): on a synthetic figure whose
// triangulation is not mirror-symmetric, and on every shared character found symmetric by
// measuring its mesh and its bones.
#include "core/geom/bvh.h"
#include "core/geom/inside_mesh.h"
#include "core/skin/bone_distance.h"
#include "core/skin/heat_weights.h"
#include "core/skin/mirror_weights.h"
#include "support/test_support.h"
#include "support/weight_meshes.h"
#include "support/weight_references.h"

#include <algorithm>
#include <iostream>

using namespace rs;
using test::bone;
using test::fine_box;
using test::weight_of;

namespace {

SkinWeights weights(const Mesh& m, const std::vector<Bone>& bones, const WeightParams& params, WeightReport* report) {
    WeightOptions o;
    o.params = params;
    return compute_skin_weights(m, bones, o, report);
}

bool reported(const WeightReport& r, const std::string& bone, const std::string& words) {
    return std::any_of(r.bones.begin(), r.bones.end(),
                       [&](const BoneTreatment& t) { return t.bone == bone && t.treatment.find(words) != std::string::npos; });
}

// The largest difference between a vertex's weights and its mirror image's, bones mapped to
// their twins; vertices without an image are skipped.
float mirror_error(const SkinWeights& w, const std::vector<int>& vertex_mirror, const std::vector<int>& bone_mirror, size_t bones) {
    float worst = 0.0f;
    for (size_t v = 0; v < vertex_mirror.size(); ++v) {
        if (vertex_mirror[v] < 0) continue;
        for (size_t b = 0; b < bones; ++b)
            if (bone_mirror[b] >= 0)
                worst = std::max(worst, std::abs(weight_of(w, v, int(b)) - weight_of(w, size_t(vertex_mirror[v]), bone_mirror[b])));
    }
    return worst;
}

}  // namespace

TEST(WeightTreatments, ARootStandingOnTheGroundHeatsNothing) {
    // A body from y = 0.7 to 1.3; the root runs from the ground at the origin up to the spine,
    // entering the body at 70% of its length.
    const Mesh body = fine_box({0.3f, 0.3f, 0.3f}, 8, {0.0f, 1.0f, 0.0f});
    const std::vector<Bone> bones = {bone("root", {0, 0, 0}, {0, 1, 0}), bone("spine", {0, 1, 0}, {0, 1.25f, 0})};
    WeightReport r;
    const SkinWeights w = weights(body, bones, WeightParams{}, &r);
    EXPECT_TRUE(reported(r, "root", "no heat"));
    for (size_t v = 0; v < body.vertex_count(); ++v) EXPECT_EQ(weight_of(w, v, 0), 0.0f) << v;
    // Without the treatment the root takes the belly (the test can fail).
    WeightParams keep;
    keep.drop_outside_parents = false;
    const SkinWeights kept = weights(body, bones, keep, nullptr);
    float belly = 0.0f;
    for (size_t v = 0; v < body.vertex_count(); ++v) belly += weight_of(kept, v, 0);
    EXPECT_GT(belly, 10.0f);
}

TEST(WeightTreatments, AReAimedLeafStopsWhereAnotherBonesHeadIsNearer) {
    // A limb (y 0..1) whose shin's guessed tail points out sideways, and a foot bone hung from
    // elsewhere with its head low in the limb (an IK foot): the shin is re-aimed down the
    // limb and stopped halfway to the foot's head, at y = 0.3.
    const Mesh limb = fine_box({0.1f, 0.5f, 0.1f}, 8, {0.0f, 0.5f, 0.0f});
    const std::vector<Bone> bones = {bone("thigh", {0, 1, 0}, {0, 0.5f, 0}), bone("shin", {0, 0.5f, 0}, {0.8f, 0.3f, 0}),
                                     bone("foot", {0, 0.1f, 0}, {0, 0.1f, 0.05f})};
    const TriangleBvh bvh(limb.positions, limb.indices);
    std::vector<BoneTreatment> treated;
    const std::vector<Bone> s = source_bones(bones, bvh, InsideMesh(limb), WeightParams{}, &treated);
    EXPECT_NEAR(s[1].tail.y, 0.3f, 0.03f);
    EXPECT_NEAR(s[1].tail.x, 0.0f, 0.05f);
    EXPECT_EQ(treated.size(), 2u);  // re-aimed, then stopped
    WeightParams free;
    free.leaf_stops_at_heads = false;
    EXPECT_LT(source_bones(bones, bvh, InsideMesh(limb), free)[1].tail.y, 0.1f);  // without: down past the foot
    // Weighted, the bottom of the limb follows the foot, the middle the shin.
    WeightReport r;
    const SkinWeights w = weights(limb, bones, WeightParams{}, &r);
    for (size_t v = 0; v < limb.vertex_count(); ++v) {
        const float y = limb.positions[v].y;
        if (y < 0.05f) {
            EXPECT_GT(weight_of(w, v, 2), 0.9f) << y;
        } else if (std::abs(y - 0.4f) < 0.02f) {
            EXPECT_GT(weight_of(w, v, 1), 0.5f) << y;
        }
    }
}

TEST(WeightTreatments, MirroredVerticesGetMirroredWeightsByConstruction) {
    // A torso and two arms whose quads are all split along the same diagonal, so the mesh's
    // triangulation (and its Laplacian) is not mirror-symmetric; vertex order is not either.
    Mesh m = fine_box({0.15f, 0.5f, 0.15f}, 6);
    m = test::merged(m, fine_box({0.3f, 0.08f, 0.08f}, 6, {0.46f, 0.3f, 0.0f}));
    m = test::merged(fine_box({0.3f, 0.08f, 0.08f}, 6, {-0.46f, 0.3f, 0.0f}), m);
    const std::vector<Bone> bones = {bone("spine", {0, -0.4f, 0}, {0, 0.4f, 0}), bone("arm.L", {0.16f, 0.3f, 0}, {0.5f, 0.3f, 0}),
                                     bone("hand.L", {0.5f, 0.3f, 0}, {0.74f, 0.3f, 0}), bone("arm.R", {-0.16f, 0.3f, 0}, {-0.5f, 0.3f, 0}),
                                     bone("hand.R", {-0.5f, 0.3f, 0}, {-0.74f, 0.3f, 0})};
    const std::vector<int> vm = mirror_points(m.positions, 1e-5f), bm = mirror_bones(bones, 1e-5f);
    ASSERT_EQ(std::count(vm.begin(), vm.end(), -1), 0);
    ASSERT_EQ(bm, (std::vector<int>{0, 3, 4, 1, 2}));
    WeightReport r;
    const SkinWeights w = weights(m, bones, WeightParams{}, &r);
    EXPECT_TRUE(r.symmetric);
    EXPECT_LT(mirror_error(w, vm, bm, bones.size()), 1e-5f);
    WeightParams off;
    off.symmetrize = false;
    std::cout << "mirror error without symmetrizing: " << mirror_error(weights(m, bones, off, nullptr), vm, bm, bones.size()) << "\n";
}

TEST(WeightTreatments, EverySymmetricSharedCharacterGetsMirroredWeights) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    int symmetric = 0;
    for (const test::WeightCase& c : test::load_weight_cases()) {
        // Symmetric when every vertex has an image within 1e-4 of the diagonal and every
        // deform bone a twin within 1e-3 (the tolerances compute_skin_weights uses).
        const float diagonal = glm::length(compute_bounds(c.mesh).size());
        const std::vector<int> vm = mirror_points(c.mesh.positions, 1e-4f * diagonal), bm = mirror_bones(c.bones, 1e-3f * diagonal);
        bool bones_ok = true;
        for (size_t b = 0; b < c.bones.size(); ++b) bones_ok = bones_ok && (!c.bones[b].deform || bm[b] >= 0);
        const bool mesh_ok = std::count(vm.begin(), vm.end(), -1) == 0;
        std::cout << c.name << ": mesh " << (mesh_ok ? "symmetric" : "not symmetric") << ", bones "
                  << (bones_ok ? "symmetric" : "not symmetric") << "\n";
        if (!mesh_ok || !bones_ok) continue;
        ++symmetric;
        WeightReport r;
        const SkinWeights w = weights(c.mesh, c.bones, WeightParams{}, &r);
        EXPECT_TRUE(r.symmetric) << c.name;
        EXPECT_LT(mirror_error(w, vm, bm, c.bones.size()), 1e-3f) << c.name;
    }
    EXPECT_GE(symmetric, 1);
}
