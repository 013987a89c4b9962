// Weight painting's numbers (core/skin/paint_*.h): each brush's value on a vertex of known
// weights, the rules every dab keeps (sum 1, no negatives, at most the slots, locked joints
// untouched), smoothing's convergence toward the neighbours' mean, X-mirror on the bundled
// symmetric biped, the whole-mesh commands, the painted record of a project (compact, by
// joint name) and the undo steps of painting.
#include "core/document/weights_history.h"
#include "core/io/mesh_load.h"
#include "core/project/painted_weights.h"
#include "core/project/scene.h"
#include "core/skin/paint_brush.h"
#include "core/skin/paint_commands.h"
#include "core/skin/paint_pick.h"
#include "support/test_support.h"
#include "support/weight_meshes.h"

#include <cmath>
#include <random>

using namespace rs;
using rs::test::weight_of;

namespace {

// Every vertex given the same weights, `slots` slots.
SkinWeights uniform(size_t vertices, std::vector<std::pair<int, float>> list, int slots = 4) {
    SkinWeights w;
    w.slots = slots;
    w.bones.assign(vertices * size_t(slots), 0);
    w.weights.assign(vertices * size_t(slots), 0.0f);
    for (size_t v = 0; v < vertices; ++v)
        for (size_t i = 0; i < list.size(); ++i) w.bones[v * size_t(slots) + i] = uint16_t(list[i].first), w.weights[v * size_t(slots) + i] = list[i].second;
    return w;
}

// A brush that reaches the whole of a small mesh at full falloff.
Brush everywhere(BrushTool tool, float strength) {
    Brush b;
    b.tool = tool, b.strength = strength, b.radius = 100.0f, b.falloff = Falloff::Constant;
    return b;
}

// Asserts the rules of valid weights on every vertex; returns the largest |sum - 1|.
void expect_valid(const SkinWeights& w, int max_influences) {
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        double sum = 0.0;
        int used = 0;
        for (int s = 0; s < w.slots; ++s) {
            const float x = w.weights[v * size_t(w.slots) + size_t(s)];
            ASSERT_TRUE(std::isfinite(x) && x >= 0.0f) << "vertex " << v;
            sum += x, used += x > 0.0f;
        }
        ASSERT_NEAR(sum, 1.0, 1e-5) << "vertex " << v;
        ASSERT_LE(used, max_influences) << "vertex " << v;
    }
}

WeightPainter box_painter() { return WeightPainter(make_paint_surface(test::fine_box(glm::vec3(0.5f), 4))); }

}  // namespace

TEST(PaintBrush, FalloffIsOneAtTheCentreHalfWayHalfAndZeroAtTheRim) {
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Smooth, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Smooth, 0.5f), 0.5f);
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Smooth, 0.25f), 1.0f - 0.0625f * 2.5f);  // 1 - 3t^2 + 2t^3
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Smooth, 1.0f), 0.0f);
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Linear, 0.25f), 0.75f);
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Constant, 0.99f), 1.0f);
    EXPECT_FLOAT_EQ(brush_falloff(Falloff::Constant, 1.0f), 0.0f);
}

TEST(PaintBrush, AddOfStrengthSOnWeightWGivesWPlusSAndTheOthersTakeUpTheRest) {
    WeightPainter p = box_painter();
    SkinWeights w = uniform(p.surface().welded_of.size(), {{0, 0.6f}, {1, 0.3f}, {2, 0.1f}});
    Dab d;
    d.joint = 1;
    p.dab(w, everywhere(BrushTool::Add, 0.2f), d, {});
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        EXPECT_NEAR(weight_of(w, v, 1), 0.5f, 1e-6f);            // 0.3 + 0.2
        EXPECT_NEAR(weight_of(w, v, 0), 0.6f * 0.5f / 0.7f, 1e-6f);  // the others scaled to 0.5, keeping their ratio
        EXPECT_NEAR(weight_of(w, v, 2), 0.1f * 0.5f / 0.7f, 1e-6f);
    }
    expect_valid(w, 4);
    // Add past 1 stops at 1: the joint takes all.
    p.dab(w, everywhere(BrushTool::Add, 0.9f), d, {});
    EXPECT_FLOAT_EQ(weight_of(w, 0, 1), 1.0f);
    EXPECT_FLOAT_EQ(weight_of(w, 0, 0), 0.0f);
}

TEST(PaintBrush, SubtractAndReplaceGiveTheirValues) {
    WeightPainter p = box_painter();
    const size_t n = p.surface().welded_of.size();
    SkinWeights w = uniform(n, {{0, 0.6f}, {1, 0.4f}});
    Dab d;
    d.joint = 0;
    p.dab(w, everywhere(BrushTool::Subtract, 0.25f), d, {});
    EXPECT_NEAR(weight_of(w, 3, 0), 0.35f, 1e-6f);
    EXPECT_NEAR(weight_of(w, 3, 1), 0.65f, 1e-6f);
    Brush replace = everywhere(BrushTool::Replace, 0.5f);
    replace.value = 0.15f;  // halfway from 0.35 toward 0.15
    p.dab(w, replace, d, {});
    EXPECT_NEAR(weight_of(w, 3, 0), 0.25f, 1e-6f);
    EXPECT_NEAR(weight_of(w, 3, 1), 0.75f, 1e-6f);
    // Subtracting the only joint of a vertex leaves it: its weight has nowhere to go.
    SkinWeights single = uniform(n, {{2, 1.0f}});
    d.joint = 2;
    EXPECT_TRUE(p.dab(single, everywhere(BrushTool::Subtract, 0.5f), d, {}).empty());
    EXPECT_FLOAT_EQ(weight_of(single, 0, 2), 1.0f);
}

TEST(PaintBrush, FalloffWeighsTheDabByDistanceInsideTheRadiusOnly) {
    WeightPainter p = box_painter();
    SkinWeights w = uniform(p.surface().welded_of.size(), {{0, 1.0f}});
    Brush b;
    b.tool = BrushTool::Add, b.strength = 1.0f, b.radius = 0.6f, b.falloff = Falloff::Linear;
    Dab d;
    d.joint = 1;
    d.centre = glm::vec3(0.5f, 0.5f, 0.5f);  // a corner of the box
    p.dab(w, b, d, {});
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        const float dist = glm::length(p.surface().positions[size_t(p.surface().welded_of[v])] - d.centre);
        EXPECT_NEAR(weight_of(w, v, 1), std::max(0.0f, 1.0f - dist / 0.6f), 1e-6f) << v;
    }
}

TEST(PaintBrush, LockedJointsKeepTheirWeightsAndTheOthersTakeUpTheDifference) {
    WeightPainter p = box_painter();
    SkinWeights w = uniform(p.surface().welded_of.size(), {{0, 0.5f}, {1, 0.3f}, {2, 0.2f}});
    PaintLocks locks;
    locks.locked = {0, 0, 1};  // joint 2 locked
    Dab d;
    d.joint = 0;
    p.dab(w, everywhere(BrushTool::Add, 0.2f), d, locks);
    EXPECT_FLOAT_EQ(weight_of(w, 5, 2), 0.2f);
    EXPECT_NEAR(weight_of(w, 5, 0), 0.7f, 1e-6f);
    EXPECT_NEAR(weight_of(w, 5, 1), 0.1f, 1e-6f);
    p.dab(w, everywhere(BrushTool::Add, 0.5f), d, locks);  // capped at 1 - 0.2
    EXPECT_FLOAT_EQ(weight_of(w, 5, 2), 0.2f);
    EXPECT_NEAR(weight_of(w, 5, 0), 0.8f, 1e-6f);
    EXPECT_FLOAT_EQ(weight_of(w, 5, 1), 0.0f);
    // Painting the locked joint itself changes nothing.
    const SkinWeights before = w;
    d.joint = 2;
    EXPECT_TRUE(p.dab(w, everywhere(BrushTool::Add, 0.5f), d, locks).empty());
    EXPECT_EQ(w.weights, before.weights);
    // Blur moves only the unlocked joints.
    p.dab(w, everywhere(BrushTool::Blur, 1.0f), d, locks);
    EXPECT_FLOAT_EQ(weight_of(w, 5, 2), 0.2f);
}

TEST(PaintBrush, APaintedJointBeyondTheSlotsPushesOutTheSmallestInfluence) {
    WeightPainter p = box_painter();
    SkinWeights w = uniform(p.surface().welded_of.size(), {{0, 0.4f}, {1, 0.3f}, {2, 0.2f}, {3, 0.1f}});
    Dab d;
    d.joint = 4;
    p.dab(w, everywhere(BrushTool::Add, 0.3f), d, {});
    expect_valid(w, 4);
    EXPECT_NEAR(weight_of(w, 0, 4), 0.3f, 1e-6f);
    EXPECT_FLOAT_EQ(weight_of(w, 0, 3), 0.0f);                  // the smallest left
    EXPECT_NEAR(weight_of(w, 0, 0), 0.7f * 0.4f / 0.9f, 1e-6f);  // the rest share 0.7 by their ratio
    EXPECT_NEAR(weight_of(w, 0, 2), 0.7f * 0.2f / 0.9f, 1e-6f);
}

TEST(PaintBrush, OneFullSmoothDabSetsEachVertexToItsNeighboursMeanAndRepeatedDabsConverge) {
    WeightPainter p = box_painter();
    const PaintSurface& s = p.surface();
    SkinWeights w = uniform(s.welded_of.size(), {{0, 1.0f}});
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (size_t v = 0; v < w.vertex_count(); ++v) {  // two joints, random split (welded: one value per position)
        const float a = u(rng);
        w.bones[v * 4] = 0, w.weights[v * 4] = a, w.bones[v * 4 + 1] = 1, w.weights[v * 4 + 1] = 1.0f - a;
    }
    auto value = [&](int welded) { return weight_of(w, size_t(s.representative(welded)), 0); };
    auto mean_of_neighbours = [&](int welded) {
        double m = 0.0;
        for (int nb : s.neighbours_of(welded)) m += value(nb);
        return m / double(s.neighbours_of(welded).size());
    };
    std::vector<double> expected(s.size());
    for (size_t i = 0; i < s.size(); ++i) expected[i] = mean_of_neighbours(int(i));
    auto spread = [&] {
        double worst = 0.0;
        for (size_t i = 0; i < s.size(); ++i) worst = std::max(worst, std::abs(value(int(i)) - mean_of_neighbours(int(i))));
        return worst;
    };
    const double spread0 = spread();
    Dab d;
    d.joint = 0;
    p.dab(w, everywhere(BrushTool::Smooth, 1.0f), d, {});
    for (size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(value(int(i)), expected[i], 1e-6) << i;
    for (int k = 0; k < 60; ++k) p.dab(w, everywhere(BrushTool::Smooth, 0.5f), d, {});
    EXPECT_GT(spread0, 0.3);
    EXPECT_LT(spread(), 0.01 * spread0);
    expect_valid(w, 4);
}

TEST(PaintBrush, RandomStrokesOfEveryBrushKeepEveryVertexValid) {
    WeightPainter p = box_painter();
    SkinWeights w = uniform(p.surface().welded_of.size(), {{0, 0.25f}, {1, 0.25f}, {2, 0.25f}, {3, 0.25f}});
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-0.6f, 0.6f), s(0.0f, 1.0f);
    PaintLocks locks;
    locks.locked = {0, 0, 0, 0, 0, 1};
    for (int k = 0; k < 300; ++k) {
        Brush b;
        b.tool = BrushTool(k % 5), b.strength = s(rng), b.radius = 0.1f + 0.5f * s(rng), b.value = s(rng);
        b.falloff = Falloff(k % 3), b.x_mirror = k % 2;
        Dab d;
        d.centre = glm::vec3(u(rng), u(rng), u(rng));
        d.joint = int(rng() % 7);
        p.dab(w, b, d, locks, {1, 0, 2, 4, 3, 5, 6});
        expect_valid(w, 4);
        if (HasFatalFailure()) return;
    }
    for (size_t v = 0; v < w.vertex_count(); ++v) EXPECT_FLOAT_EQ(weight_of(w, v, 5), 0.0f);  // locked at 0 stays 0
}

// The bundled biped is mirror-symmetric vertex for vertex: X-mirror must give the mirrored
// vertex the mirrored joint's value.
TEST(PaintBrush, XMirrorWritesTheMirroredVertexsMirroredJointOnTheSymmetricBiped) {
    const Mesh mesh = load_mesh(bundled_sample("biped"));
    WeightPainter p(make_paint_surface(mesh));
    const PaintSurface& s = p.surface();
    // Joints: 0 centre, 1 left (+x), 2 right; symmetric weights from |x|.
    SkinWeights w = uniform(mesh.vertex_count(), {{0, 1.0f}});
    const Bounds b = compute_bounds(mesh);
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
        const float x = mesh.positions[v].x / b.max.x, side = std::clamp(std::abs(x), 0.0f, 1.0f) * 0.8f;
        w.bones[v * 4] = 0, w.weights[v * 4] = 1.0f - side;
        if (side > 0.0f) w.bones[v * 4 + 1] = uint16_t(x > 0.0f ? 1 : 2), w.weights[v * 4 + 1] = side;
    }
    const std::vector<int> twins{0, 2, 1};
    Brush brush;
    brush.tool = BrushTool::Add, brush.strength = 0.3f, brush.radius = 0.08f * s.diagonal, brush.x_mirror = true;
    Dab d;
    d.joint = 1;
    size_t painted = 0;
    for (int k = 0; k < 8; ++k) {  // a stroke along the left arm
        d.centre = glm::vec3(0.2f * b.max.x + 0.08f * float(k) * b.max.x, b.center().y + 0.15f * b.size().y, 0.0f);
        painted += p.dab(w, brush, d, {}, twins).size();
    }
    brush.tool = BrushTool::Smooth;
    d.joint = 2;
    painted += p.dab(w, brush, d, {}, twins).size();  // the right arm's joint smoothed there, mirrored too
    EXPECT_GT(painted, 200u);
    size_t pairs = 0;
    float worst = 0.0f;
    for (size_t i = 0; i < s.size(); ++i) {
        const int m = s.mirror[i];
        if (m < 0) continue;
        ++pairs;
        const size_t v = size_t(s.representative(int(i))), mv = size_t(s.representative(m));
        for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(weight_of(w, v, j) - weight_of(w, mv, twins[size_t(j)])));
    }
    EXPECT_GT(pairs, 0.99 * double(s.size()));
    EXPECT_LT(worst, 1e-6f);
    expect_valid(w, 4);
}

TEST(PaintBrush, FrontOnlySkipsVerticesFacingAway) {
    WeightPainter p = box_painter();
    const Mesh m = test::fine_box(glm::vec3(0.5f), 4);
    std::vector<glm::vec3> normals(m.vertex_count());
    for (size_t v = 0; v < m.vertex_count(); ++v) normals[v] = glm::vec3(0, 0, m.positions[v].z > 0 ? 1 : -1);
    SkinWeights w = uniform(m.vertex_count(), {{0, 1.0f}});
    Dab d;
    d.joint = 1, d.view = glm::vec3(0, 0, -1), d.normals = &normals;  // looking down -z at the +z face
    p.dab(w, everywhere(BrushTool::Add, 1.0f), d, {});
    for (size_t v = 0; v < m.vertex_count(); ++v) EXPECT_FLOAT_EQ(weight_of(w, v, 1), m.positions[v].z > 0 ? 1.0f : 0.0f) << v;
}

TEST(PaintCommands, PruneDropsUnlockedInfluencesBelowTheThresholdAndRenormalises) {
    SkinWeights w = uniform(3, {{0, 0.7f}, {1, 0.25f}, {2, 0.05f}});
    PaintLocks none;
    EXPECT_EQ(prune_weights_below(w, 0.1f, none), 3u);
    EXPECT_NEAR(weight_of(w, 1, 0), 0.7f / 0.95f, 1e-6f);
    EXPECT_FLOAT_EQ(weight_of(w, 1, 2), 0.0f);
    SkinWeights locked = uniform(3, {{0, 0.7f}, {1, 0.25f}, {2, 0.05f}});
    PaintLocks l;
    l.locked = {0, 0, 1};
    EXPECT_EQ(prune_weights_below(locked, 0.1f, l), 0u);  // the small one is locked
}

TEST(PaintCommands, MirrorLeftToRightMakesTheBipedsWeightsMirrorImages) {
    const Mesh mesh = load_mesh(bundled_sample("biped"));
    const PaintSurface s = make_paint_surface(mesh);
    SkinWeights w = uniform(mesh.vertex_count(), {{0, 1.0f}});
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {  // asymmetric: joint 1 by height, only on the left
        const float t = mesh.positions[v].x > 0.0f ? std::clamp(mesh.positions[v].y, 0.0f, 0.9f) : 0.0f;
        w.weights[v * 4] = 1.0f - t;
        if (t > 0.0f) w.bones[v * 4 + 1] = 1, w.weights[v * 4 + 1] = t;
    }
    const std::vector<int> twins{0, 2, 1};
    size_t unmatched = 99;
    EXPECT_GT(mirror_weights_side(w, s, twins, true, {}, &unmatched), 1000u);
    EXPECT_EQ(unmatched, 0u);
    float worst = 0.0f;
    for (size_t i = 0; i < s.size(); ++i) {
        const size_t v = size_t(s.representative(int(i))), mv = size_t(s.representative(s.mirror[i]));
        for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(weight_of(w, v, j) - weight_of(w, mv, twins[size_t(j)])));
        if (mesh.positions[v].x > 0.01f) {
            EXPECT_EQ(weight_of(w, v, 2), 0.0f);
        }
    }
    EXPECT_LT(worst, 1e-6f);
    expect_valid(w, 4);
}

TEST(PaintCommands, SmoothJointLowersTheJointsSpreadAndBlendBringsBackTheAutomaticWeights) {
    const PaintSurface s = make_paint_surface(test::fine_box(glm::vec3(0.5f), 6));
    const size_t n = s.welded_of.size();
    SkinWeights automatic = uniform(n, {{0, 1.0f}});
    for (size_t v = 0; v < n; ++v) {
        const float t = std::clamp(s.positions[size_t(s.welded_of[v])].y + 0.5f, 0.0f, 1.0f);  // joint 1 rises with y
        automatic.weights[v * 4] = 1.0f - t;
        if (t > 0.0f) automatic.bones[v * 4 + 1] = 1, automatic.weights[v * 4 + 1] = t;
    }
    SkinWeights w = uniform(n, {{0, 0.5f}, {2, 0.5f}});  // "painted": joint 2 everywhere
    EXPECT_EQ(blend_automatic_weights(w, automatic, {0, 1}, 1.0f, {}), n);
    for (size_t v = 0; v < n; ++v) {
        EXPECT_NEAR(weight_of(w, v, 1), weight_of(automatic, v, 1), 1e-6f);  // the group gets its automatic share
        EXPECT_NEAR(weight_of(w, v, 0), weight_of(automatic, v, 0), 1e-6f);
        EXPECT_FLOAT_EQ(weight_of(w, v, 2), 0.0f);  // the automatic weights give the group everything here
    }
    SkinWeights half = uniform(n, {{0, 0.5f}, {2, 0.5f}});
    blend_automatic_weights(half, automatic, {1}, 0.5f, {});
    for (size_t v = 0; v < n; ++v) EXPECT_NEAR(weight_of(half, v, 1), 0.5f * weight_of(automatic, v, 1), 1e-6f);
    expect_valid(half, 4);
    // Smoothing a step in joint 1 spreads it: fewer vertices at exactly 0 or 1.
    SkinWeights step = uniform(n, {{0, 1.0f}});
    for (size_t v = 0; v < n; ++v)
        if (s.positions[size_t(s.welded_of[v])].y > 0.0f) {
            step.bones[v * 4] = 1;
        }
    auto hard = [&](const SkinWeights& x) {
        size_t k = 0;
        for (size_t v = 0; v < n; ++v) k += weight_of(x, v, 1) == 0.0f || weight_of(x, v, 1) == 1.0f;
        return k;
    };
    EXPECT_EQ(hard(step), n);
    EXPECT_GT(smooth_joint_weights(step, s, 1, 4, 0.5f, {}), n / 4);
    EXPECT_LT(hard(step), n * 3 / 4);
    expect_valid(step, 4);
}

TEST(PaintedWeights, OnlyTheChangedVerticesAreKeptAndApplyingThemGivesThePaintedWeightsBack) {
    const std::vector<std::string> joints{"C_hips_jnt", "L_arm_jnt", "R_arm_jnt"};
    const SkinWeights automatic = uniform(100, {{0, 0.5f}, {1, 0.5f}});
    SkinWeights painted = automatic;
    painted.bones[7 * 4 + 1] = 2;  // vertex 7: R_arm instead of L_arm
    painted.weights[42 * 4] = 0.75f, painted.weights[42 * 4 + 1] = 0.25f;  // largest first, as SkinWeights keeps them
    const PaintedWeights diff = painted_weights_from(joints, painted, &automatic);
    EXPECT_FALSE(diff.whole);
    EXPECT_EQ(diff.vertices, (std::vector<uint32_t>{7, 42}));
    const PaintedWeights back = painted_weights_from_json(json::parse(painted_weights_json(diff).dump()), "p.rig.json");
    std::vector<std::string> notes;
    const SkinWeights restored = apply_painted_weights(back, joints, automatic, &notes);
    EXPECT_TRUE(notes.empty());
    EXPECT_EQ(restored.weights, painted.weights);
    EXPECT_EQ(restored.bones, painted.bones);
    // Everything changed: the whole set is the smaller text.
    SkinWeights all = uniform(100, {{1, 1.0f}});
    EXPECT_TRUE(painted_weights_from(joints, all, &automatic).whole);
}

TEST(PaintedWeights, JointsRenamedSinceThePaintingAreRemappedByNameWithANoteNamingTheLost) {
    const std::vector<std::string> old_joints{"C_hips_jnt", "L_arm_jnt", "L_horn_jnt"};
    SkinWeights painted = uniform(4, {{0, 0.25f}, {1, 0.5f}, {2, 0.25f}});
    const PaintedWeights record = painted_weights_from(old_joints, painted, nullptr);
    const std::vector<std::string> new_joints{"L_arm_jnt", "C_root_jnt", "C_hips_jnt"};  // reordered, horn gone
    const SkinWeights automatic = uniform(4, {{1, 1.0f}});
    std::vector<std::string> notes;
    const SkinWeights w = apply_painted_weights(record, new_joints, automatic, &notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("L_horn_jnt"), std::string::npos) << notes[0];
    EXPECT_NEAR(weight_of(w, 2, 0), 0.5f / 0.75f, 1e-6f);  // L_arm, now joint 0
    EXPECT_NEAR(weight_of(w, 2, 2), 0.25f / 0.75f, 1e-6f);  // C_hips, now joint 2
    // Another mesh: nothing kept, and the note says why.
    notes.clear();
    const SkinWeights other = apply_painted_weights(record, new_joints, uniform(5, {{1, 1.0f}}), &notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("4 vertices"), std::string::npos) << notes[0];
    EXPECT_EQ(other.weights, uniform(5, {{1, 1.0f}}).weights);
}

TEST(PaintedWeights, ABadWeightsFileIsOneErrorNamingTheFile) {
    const std::string dir = test::temp_dir();
    const std::string path = dir + "/bad.json";
    test::write_file(path, R"({"bones": ["a"], "weights": [[[0, 1]], [[3, 0.5]]]})");
    try {
        load_weights_file(path);
        FAIL() << "accepted a bone index out of range";
    } catch (const std::exception& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind(path, 0), 0u) << m;
        EXPECT_NE(m.find("vertex 1"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos);
    }
    test::write_file(path, R"({"bones": ["a"], "weights": [[[0, -1]]]})");
    EXPECT_THROW(load_weights_file(path), std::exception);
}

TEST(WeightsHistory, UndoRestoresEveryValueExactlyAndRedoReapplies) {
    WeightPainter p = box_painter();
    SkinWeights w = uniform(p.surface().welded_of.size(), {{0, 0.6f}, {1, 0.4f}});
    const SkinWeights before = w;
    Brush b;
    b.tool = BrushTool::Add, b.radius = 0.4f;
    Dab d;
    d.joint = 1, d.centre = glm::vec3(0.5f, 0.0f, 0.0f);
    p.dab(w, b, d, {});
    const SkinWeights after = w;
    WeightsHistory h;
    WeightsStep step = weights_step(before, after, "Paint stroke");
    EXPECT_GT(step.vertices.size(), 0u);
    EXPECT_LT(step.vertices.size(), w.vertex_count());  // only what the brush reached
    h.push(std::move(step));
    ASSERT_NE(h.undo(w), nullptr);
    EXPECT_EQ(w.weights, before.weights);
    EXPECT_EQ(w.bones, before.bones);
    ASSERT_NE(h.redo(w), nullptr);
    EXPECT_EQ(w.weights, after.weights);
    EXPECT_EQ(h.redo(w), nullptr);
}

TEST(PaintPick, TheNearestTriangleUnderTheRayAndItsPointOnTheRestMesh) {
    const Mesh m = test::box(glm::vec3(0.5f));
    const Ray ray{glm::vec3(0.3f, 0.35f, 5.0f), glm::vec3(0.0f, 0.0f, -1.0f)};
    const auto hit = pick_surface(m.positions, m.indices, ray);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->t, 4.5f, 1e-5f);  // the front face (z = 0.5), not the back one
    EXPECT_NEAR(glm::length(hit->point - glm::vec3(0.3f, 0.35f, 0.5f)), 0.0f, 1e-5f);
    EXPECT_NEAR(hit->normal.z, 1.0f, 1e-6f);  // facing the ray's origin
    std::vector<glm::vec3> moved = m.positions;  // the same triangle elsewhere: the point follows
    for (glm::vec3& p : moved) p += glm::vec3(2.0f, 0.0f, 0.0f);
    EXPECT_NEAR(glm::length(point_on(*hit, moved, m.indices) - glm::vec3(2.3f, 0.35f, 0.5f)), 0.0f, 1e-5f);
    const uint32_t corner = nearest_corner(*hit, m.indices);
    EXPECT_EQ(m.positions[corner], glm::vec3(0.5f, 0.5f, 0.5f));  // its largest barycentric: the (+, +) corner
    EXPECT_FALSE(pick_surface(m.positions, m.indices, Ray{glm::vec3(3.0f, 0.0f, 5.0f), glm::vec3(0.0f, 0.0f, -1.0f)}).has_value());
}
