// Weight painting through the Document, as the Paint Weights mode issues it: a stroke on the
// bundled biped is one undo step (undo restores every value exactly), the heat map follows,
// commands are steps too, and the painted weights survive a save and reopen and a rebuild.
#include "core/document/document.h"
#include "core/project/project.h"
#include "core/skin/joint_heat.h"
#include "support/test_support.h"

#include <chrono>
#include <memory>
#include <thread>

using namespace rs;

namespace {

void wait_for_weights(Document& d) {
    for (int i = 0; i < 6000 && d.weights_job(); ++i) {
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

std::unique_ptr<Document> built_biped() {
    auto d = std::make_unique<Document>();
    EXPECT_TRUE(d->open(bundled_sample("biped"))) << d->status();
    EXPECT_TRUE(d->build_rig()) << d->status();
    wait_for_weights(*d);
    return d;
}

int joint_named(const Document& d, const std::string& name) {
    const auto names = d.joint_names();
    for (size_t j = 0; j < names.size(); ++j)
        if (names[j] == name) return int(j);
    return -1;
}

// The surface point nearest to a point (a vertex).
glm::vec3 on_surface(const Document& d, glm::vec3 p) {
    glm::vec3 best = d.scene().mesh.positions[0];
    for (const glm::vec3& q : d.scene().mesh.positions)
        if (glm::length(q - p) < glm::length(best - p)) best = q;
    return best;
}

// Three dabs across the front of the chest's left side.
std::vector<glm::vec3> chest_dabs(const Document& d) {
    const Bounds b = d.scene().bounds;
    std::vector<glm::vec3> out;
    for (int k = 0; k < 3; ++k) out.push_back(on_surface(d, glm::vec3(0.05f + 0.03f * float(k), b.min.y + 0.7f * b.size().y, b.max.z)));
    return out;
}

// A stroke of those dabs, adding to `joint`.
void chest_stroke(Document& d, int joint, float radius) {
    Brush brush;
    brush.tool = BrushTool::Add, brush.strength = 0.5f, brush.radius = radius;
    Dab dab;
    dab.joint = joint;
    d.begin_stroke();
    for (const glm::vec3& c : chest_dabs(d)) {
        dab.centre = c;
        d.paint_dab(brush, dab);
    }
    d.end_stroke();
}

}  // namespace

TEST(DocumentPaint, AStrokeRaisesTheJointUnderItOnlyAndOneUndoRestoresEveryValue) {
    auto d = built_biped();
    ASSERT_TRUE(d->can_paint());
    const int joint = joint_named(*d, "L_clavicle_jnt");
    ASSERT_GE(joint, 0);
    d->set_paint_mode(true);
    ASSERT_TRUE(d->paint_mode());
    d->show_heat(joint);
    const SkinWeights before = *d->weights();
    const std::vector<float> heat_before = d->heat();
    const uint64_t heat_rev = d->revisions().heat, weights_rev = d->revisions().weights;
    const float radius = 0.06f;
    chest_stroke(*d, joint, radius);
    const std::vector<float> heat_after = d->heat();
    EXPECT_GT(d->revisions().heat, heat_rev);
    EXPECT_GT(d->revisions().weights, weights_rev);
    const std::vector<glm::vec3> dabs = chest_dabs(*d);
    size_t gained = 0, outside_changed = 0;
    for (size_t v = 0; v < heat_after.size(); ++v) {
        const glm::vec3 p = d->scene().mesh.positions[v];
        float nearest = 1e9f;
        for (const glm::vec3& c : dabs) nearest = std::min(nearest, glm::length(p - c));
        if (nearest >= radius) outside_changed += heat_after[v] != heat_before[v];
        else if (nearest < 0.5f * radius) gained += heat_after[v] > heat_before[v] || heat_before[v] == 1.0f;
    }
    EXPECT_GT(gained, 20u);
    EXPECT_EQ(outside_changed, 0u);
    EXPECT_TRUE(d->dirty());
    d->undo();  // in Paint Weights, undo takes the stroke back
    EXPECT_EQ(d->weights()->weights, before.weights);
    EXPECT_EQ(d->weights()->bones, before.bones);
    EXPECT_EQ(d->heat(), heat_before);
    d->redo();
    EXPECT_EQ(d->heat(), heat_after);
}

TEST(DocumentPaint, PaintedWeightsSurviveSaveReopenAndARebuildAndResetBringsBackTheAutomatic) {
    auto d = built_biped();
    const int joint = joint_named(*d, "L_clavicle_jnt");
    d->set_paint_mode(true);
    const SkinWeights automatic = *d->weights();
    chest_stroke(*d, joint, 0.06f);
    const SkinWeights painted = *d->weights();
    ASSERT_NE(painted.weights, automatic.weights);
    ASSERT_TRUE(d->scene().project.painted.has_value());
    EXPECT_FALSE(d->scene().project.painted->whole);  // a stroke: only its vertices are stored
    EXPECT_LT(d->scene().project.painted->vertices.size(), painted.vertex_count() / 10);
    const std::string path = test::temp_dir() + "/painted.rig.json";
    ASSERT_TRUE(d->save_as(path)) << d->status();

    Document reopened;
    ASSERT_TRUE(reopened.open(path)) << reopened.status();
    ASSERT_TRUE(reopened.build_rig());
    wait_for_weights(reopened);
    ASSERT_TRUE(reopened.weights().has_value());
    EXPECT_EQ(reopened.weights()->weights, painted.weights);
    EXPECT_EQ(reopened.weights()->bones, painted.bones);

    // Rebuilt with the same joints: kept.
    ASSERT_TRUE(d->build_rig());
    wait_for_weights(*d);
    EXPECT_EQ(d->weights()->weights, painted.weights);

    d->set_paint_mode(true);
    ASSERT_TRUE(d->reset_weights());
    EXPECT_EQ(d->weights()->weights, automatic.weights);
    EXPECT_FALSE(d->scene().project.painted.has_value());
    d->undo();
    EXPECT_EQ(d->weights()->weights, painted.weights);
}

TEST(DocumentPaint, CommandsAreUndoStepsAndLockedJointsKeepTheirWeights) {
    auto d = built_biped();
    d->set_paint_mode(true);
    const int shoulder = joint_named(*d, "L_shoulder_jnt"), clavicle = joint_named(*d, "L_clavicle_jnt");
    ASSERT_GE(shoulder, 0);
    ASSERT_GE(clavicle, 0);
    const SkinWeights automatic = *d->weights();
    d->set_joint_locked(clavicle, true);
    ASSERT_TRUE(d->smooth_joint_weights(shoulder, 6, 0.5f));
    const std::vector<float> clavicle_before = joint_heat(automatic, clavicle), clavicle_after = joint_heat(*d->weights(), clavicle);
    size_t diff = 0;
    for (size_t v = 0; v < clavicle_before.size(); ++v) diff += std::abs(clavicle_before[v] - clavicle_after[v]) > 1e-6f;
    EXPECT_EQ(diff, 0u);
    EXPECT_NE(d->weights()->weights, automatic.weights);
    d->undo();
    EXPECT_EQ(d->weights()->weights, automatic.weights);

    // Mirror right to left after painting the left: the left gets the right's weights back.
    d->set_joint_locked(clavicle, false);
    chest_stroke(*d, clavicle, 0.06f);
    ASSERT_TRUE(d->mirror_weights(false));
    size_t restored = 0, total = 0;
    for (size_t v = 0; v < automatic.vertex_count(); ++v) {
        if (d->scene().mesh.positions[v].x < 0.01f) continue;
        ++total;
        bool same = true;
        for (int s = 0; s < automatic.slots; ++s)
            same &= std::abs(d->weights()->weights[v * 4 + size_t(s)] - automatic.weights[v * 4 + size_t(s)]) < 1e-5f;
        restored += same;
    }
    EXPECT_GT(double(restored), 0.97 * double(total));  // the automatic weights are symmetric (to 1e-3 near the plane)
    ASSERT_TRUE(d->reheat_joint(clavicle, 1.0f));
    ASSERT_TRUE(d->prune_weights(0.05f));
    for (size_t v = 0; v < automatic.vertex_count(); ++v)
        for (int s = 1; s < 4; ++s) {
            const float w = d->weights()->weights[v * 4 + size_t(s)];
            ASSERT_TRUE(w == 0.0f || w >= 0.05f * 0.999f) << v;
        }
}
