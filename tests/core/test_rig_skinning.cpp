// The one place the skin's view of a rig is computed: joint worlds, skinning matrices (world
// times inverse bind), a joint's heat map, and the background weights job.
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/joint_heat.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "core/skin/weights_job.h"
#include "support/test_support.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace rs;

namespace {
struct Built {
    Scene scene = open_scene(bundled_sample("biped"));
    Rig rig = build_scene_rig(scene).result.rig;
};
}  // namespace

TEST(RigSkinning, MatricesAreJointWorldsTimesInverseBinds) {
    Built b;
    RigState state;
    state.resize(b.rig);
    evaluate(b.rig, rest_pose(b.rig), state);
    for (const glm::mat4& m : rig_skinning_matrices(b.rig, state))  // rest: the identity
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) ASSERT_NEAR(m[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
    RigPose pose = rest_pose(b.rig);
    pose.channels[b.rig.find_control("L_shoulderFk_ctrl")].rotate = {10.0f, 20.0f, 60.0f};
    pose.channels[b.rig.find_control("C_head_ctrl")].rotate = {0.0f, 35.0f, 0.0f};
    evaluate(b.rig, pose, state);
    const size_t n = b.rig.skeleton.joints.size();
    std::vector<glm::mat4> world(n), skin(n);
    joint_worlds(b.rig, state, world);
    const std::vector<glm::mat4> inverse_bind = inverse_bind_matrices(b.rig.skeleton);
    rig_skinning_matrices(b.rig, state, inverse_bind, skin);
    const std::vector<glm::mat4> again = rig_skinning_matrices(b.rig, state);
    const int wrist = b.rig.skeleton.find("L_wrist_jnt");
    EXPECT_EQ(world[wrist], joint_world(b.rig, state, wrist));
    for (size_t j = 0; j < n; ++j) {
        EXPECT_EQ(skin[j], again[j]);
        // M_j takes the rest position of joint j to its posed position.
        const glm::vec3 rest(b.rig.skeleton.joints[j].rest[3]);
        EXPECT_LT(glm::length(glm::vec3(skin[j] * glm::vec4(rest, 1.0f)) - glm::vec3(world[j][3])), 1e-5f * b.rig.height);
    }
    EXPECT_GT(glm::length(glm::vec3(world[wrist][3]) - glm::vec3(b.rig.skeleton.joints[wrist].rest[3])), 0.05f * b.rig.height);
}

TEST(JointHeat, IsTheJointsWeightPerVertex) {
    SkinWeights w;
    w.slots = 2;
    w.bones = {0, 1, 1, 1, 2, 0};  // the second vertex names joint 1 twice
    w.weights = {0.25f, 0.75f, 0.5f, 0.5f, 1.0f, 0.0f};
    EXPECT_EQ(joint_heat(w, 1), (std::vector<float>{0.75f, 1.0f, 0.0f}));
    EXPECT_EQ(joint_heat(w, 0), (std::vector<float>{0.25f, 0.0f, 0.0f}));
    EXPECT_EQ(joint_heat(w, 2), (std::vector<float>{0.0f, 0.0f, 1.0f}));
    EXPECT_TRUE(joint_heat(w, -1).empty());
}

TEST(WeightsJob, GivesBindSkinsWeightsOffThreadAndCancels) {
    Built b;
    std::atomic<int> calls{0};
    WeightOptions options;
    options.progress = [&](float) { ++calls; };
    WeightsJob job(b.scene.mesh, b.rig.skeleton, options);
    WeightsJob::Result r = job.take();  // waits
    EXPECT_TRUE(job.done());
    ASSERT_TRUE(r.weights.has_value()) << r.error;
    EXPECT_TRUE(r.error.empty());
    EXPECT_FALSE(r.cancelled);
    EXPECT_FLOAT_EQ(job.progress(), 1.0f);
    EXPECT_GT(calls.load(), 0);  // the caller's progress callback is called too
    EXPECT_FALSE(r.report.pieces.empty());
    const SkinWeights direct = bind_skin(b.scene.mesh, b.rig.skeleton);
    EXPECT_EQ(r.weights->bones, direct.bones);
    EXPECT_EQ(r.weights->weights, direct.weights);
    EXPECT_FALSE(job.take().weights.has_value());  // handed over once

    WeightsJob cancelled(b.scene.mesh, b.rig.skeleton);
    cancelled.cancel();
    const WeightsJob::Result c = cancelled.take();
    EXPECT_TRUE(c.cancelled);
    EXPECT_FALSE(c.weights.has_value());
    EXPECT_EQ(c.error, WeightsCancelled().what());
}
