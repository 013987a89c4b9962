// Skinning (LBS, DQS) and binding to the rig's skeleton (bones, twist sharing, bind matrices).
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

using namespace rs;

namespace {

SkinWeights single(const std::vector<std::pair<int, float>>& per_vertex_pair, int vertices) {
    SkinWeights w;
    w.slots = 4;
    w.bones.assign(size_t(vertices) * 4, 0);
    w.weights.assign(size_t(vertices) * 4, 0.0f);
    for (int v = 0; v < vertices; ++v)
        for (size_t i = 0; i < per_vertex_pair.size(); ++i) {
            w.bones[v * 4 + i] = uint16_t(per_vertex_pair[i].first);
            w.weights[v * 4 + i] = per_vertex_pair[i].second;
        }
    return w;
}

}  // namespace

TEST(Skinning, RestPoseLeavesTheMeshExactlyAndARigidBoneMovesItRigidly) {
    const std::vector<glm::vec3> p = {{1, 0, 0}, {0, 2, 0}, {0.5f, 0.5f, 3}};
    const std::vector<glm::vec3> n = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const SkinWeights w = single({{0, 1.0f}}, 3);
    std::vector<glm::vec3> out(3), out_n(3);
    const glm::mat4 identity(1.0f);
    skin_linear(w, std::span<const glm::mat4>(&identity, 1), p, n, out, out_n);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i], p[i]);
    const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)), glm::radians(90.0f), glm::vec3(0, 0, 1));
    for (auto skin : {skin_linear, skin_dual_quaternion}) {
        skin(w, std::span<const glm::mat4>(&m, 1), p, n, out, out_n);
        for (int i = 0; i < 3; ++i) {
            const glm::vec3 want(m * glm::vec4(p[i], 1.0f));
            EXPECT_LT(glm::length(out[i] - want), 1e-5f);
            EXPECT_LT(glm::length(out_n[i] - glm::mat3(m) * n[i]), 1e-5f);
        }
    }
}

TEST(Skinning, DualQuaternionsKeepVolumeOnATwistWhereLinearBlendingCollapses) {
    // A point at radius 1 around the X axis, half on a still bone and half on one twisted 120 deg.
    const std::vector<glm::vec3> p = {{0.5f, 1.0f, 0.0f}};
    const glm::mat4 m[2] = {glm::mat4(1.0f), glm::rotate(glm::mat4(1.0f), glm::radians(120.0f), glm::vec3(1, 0, 0))};
    const SkinWeights w = single({{0, 0.5f}, {1, 0.5f}}, 1);
    std::vector<glm::vec3> lbs(1), dqs(1);
    skin_linear(w, m, p, {}, lbs, {});
    skin_dual_quaternion(w, m, p, {}, dqs, {});
    const auto radius = [](glm::vec3 v) { return std::sqrt(v.y * v.y + v.z * v.z); };
    EXPECT_NEAR(radius(lbs[0]), 0.5f, 1e-5f);  // cos(60 deg): the candy-wrapper collapse
    EXPECT_NEAR(radius(dqs[0]), 1.0f, 1e-5f);  // the radius is kept
    EXPECT_NEAR(dqs[0].x, 0.5f, 1e-5f);
}

TEST(Skinning, SkeletonBonesAndTwistSharing) {
    const Scene scene = open_scene(bundled_sample("biped"));
    const Skeleton& s = build_scene_rig(scene).result.rig.skeleton;
    const std::vector<Bone> bones = skeleton_bones(s);
    ASSERT_EQ(bones.size(), s.joints.size());
    const int elbow = s.find("L_elbow_jnt"), wrist = s.find("L_wrist_jnt"), twist1 = s.find("L_forearmTwist1_jnt"),
              twist2 = s.find("L_forearmTwist2_jnt");
    EXPECT_EQ(bones[elbow].tail, s.joints[wrist].position());
    EXPECT_TRUE(bones[elbow].deform);
    EXPECT_FALSE(bones[twist1].deform);                 // shares the forearm's weight instead
    EXPECT_FALSE(bones[s.find("C_root_jnt")].deform);    // the placement joint deforms nothing
    EXPECT_FALSE(bones[s.find("L_indexTip_jnt")].deform);  // a tip has no bone
    // Vertices along the forearm, all on the elbow bone: they spread over elbow and twists.
    std::vector<glm::vec3> p;
    for (float t : {0.0f, 1.0f / 3.0f, 0.5f, 2.0f / 3.0f, 1.0f}) p.push_back(glm::mix(s.joints[elbow].position(), s.joints[wrist].position(), t));
    SkinWeights w = single({{elbow, 1.0f}}, int(p.size()));
    share_twist_weights(s, p, w);
    auto weight_of = [&](int v, int bone) {
        for (int i = 0; i < 4; ++i)
            if (w.bones[v * 4 + i] == bone && w.weights[v * 4 + i] > 0.0f) return w.weights[v * 4 + i];
        return 0.0f;
    };
    EXPECT_NEAR(weight_of(0, elbow), 1.0f, 1e-5f);
    EXPECT_NEAR(weight_of(1, twist1), 1.0f, 1e-4f);
    EXPECT_NEAR(weight_of(2, twist1) + weight_of(2, twist2), 1.0f, 1e-5f);
    EXPECT_NEAR(weight_of(2, twist1), 0.5f, 1e-4f);
    EXPECT_NEAR(weight_of(4, twist2), 1.0f, 1e-5f);
    for (size_t v = 0; v < p.size(); ++v) {
        float sum = 0.0f;
        for (int i = 0; i < 4; ++i) sum += w.weights[v * 4 + i];
        EXPECT_NEAR(sum, 1.0f, 1e-6f);
    }
    // Bind matrices invert the rest: the rest pose skins to the rest mesh.
    const std::vector<glm::mat4> inv = inverse_bind_matrices(s);
    const glm::mat4 id = s.joints[wrist].rest * inv[wrist];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(id[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
}
