// The export round trip through a client nobody here wrote: three.js's GLTFLoader reads each
// export and skins it (tests/support/skin_with_three.mjs), and its vertex positions must match
// RigStudio's own skinning of the same pose within 1e-5 of the character's height, on both
// bundled samples and every character in ../shared/assets, in the current pose and in a saved
// pose exported as an animation clip. RigStudio's own reader would cancel out a bug it shares
// with the writer; three.js cannot.
#include "core/pose/named_pose.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"
#include "support/test_support.h"
#include "support/three_client.h"

#include <gtest/gtest.h>

using namespace rs;

namespace {

struct Exported {
    std::string file;
    float height = 1.0f;
    std::vector<glm::vec3> rest, posed, bent;  // RigStudio's skinning: rest, current pose, the "bend" clip
};

RigPose every_control_turned(const Rig& rig, glm::vec3 degrees) {
    RigPose p = rest_pose(rig);
    for (auto& ch : p.channels) ch.rotate = degrees;
    return p;
}

std::vector<glm::vec3> skinned(const Rig& rig, const RigPose& pose, const SkinWeights& w, const std::vector<glm::vec3>& rest) {
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    const std::vector<glm::mat4> ibm = inverse_bind_matrices(rig.skeleton);
    std::vector<glm::mat4> m(ibm.size());
    for (size_t j = 0; j < m.size(); ++j) m[j] = joint_world(rig, state, int(j)) * ibm[j];
    std::vector<glm::vec3> out(rest.size());
    skin_linear(w, m, rest, {}, out, {});
    return out;
}

// Opens, builds, binds, poses (every control turned) and exports with a "bend" clip.
Exported export_posed(const std::string& mesh, const std::string& front, int influences = 4) {
    OpenOptions open;
    open.axes = Axes{front, "+Y"};
    Scene scene = open_scene(mesh, open);
    const Rig rig = build_scene_rig(scene).result.rig;
    const RigPose pose = every_control_turned(rig, {8.0f, -6.0f, 12.0f});
    const RigPose bend = every_control_turned(rig, {-12.0f, 8.0f, 20.0f});
    scene.project.library = {{"bend", capture_pose(rig, bend), ""}};
    WeightOptions w;
    w.max_influences = influences;
    const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton, w);
    ExportOptions options;
    options.poses_as_animations = true;
    options.influences = influences;
    Exported e;
    e.file = test::temp_dir() + "/export.glb";
    export_scene(scene, rig, pose, weights, options, e.file);
    e.height = rig.height;
    e.rest = scene.mesh.positions;
    e.posed = skinned(rig, pose, weights, scene.mesh.positions);
    e.bent = skinned(rig, bend, weights, scene.mesh.positions);
    return e;
}

float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    EXPECT_EQ(a.size(), b.size());
    float d = 0.0f;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, glm::distance(a[i], b[i]));
    return d;
}

void expect_three_matches(const std::string& mesh, const std::string& front) {
    const Exported e = export_posed(mesh, front);
    const test::ThreeResult posed = test::skin_with_three(e.file);
    ASSERT_TRUE(posed.ran) << posed.problem;
    EXPECT_GT(max_distance(e.posed, e.rest), 0.02f * e.height);  // the pose is far from rest
    EXPECT_LT(max_distance(posed.positions, e.posed), 1e-5f * e.height);
    const test::ThreeResult clip = test::skin_with_three(e.file, "bend");
    ASSERT_TRUE(clip.ran) << clip.problem;
    EXPECT_GT(max_distance(e.bent, e.posed), 0.02f * e.height);  // the clip is another pose
    EXPECT_LT(max_distance(clip.positions, e.bent), 1e-5f * e.height);
}

}  // namespace

TEST(GltfThree, BundledSamplesSkinInThreeAsInRigStudio) {
    for (const char* sample : {"biped", "quadruped"}) {
        SCOPED_TRACE(sample);
        expect_three_matches(bundled_sample(sample), "+Z");
    }
}

TEST(GltfThree, EverySharedCharacterSkinsInThreeAsInRigStudio) {
    RS_REQUIRE_SHARED_ASSET(probe, "Fox.glb");
    const auto characters = test::shared_characters();
    EXPECT_EQ(characters.size(), 16u);  // ../shared/assets/README.md lists 16 characters
    for (const test::SharedCharacter& c : characters) {
        SCOPED_TRACE(c.name);
        expect_three_matches(c.path, c.front);
    }
}

// What the independent client adds: with 8 influences, three.js (like many engines) reads only
// JOINTS_0/WEIGHTS_0, so the bundled biped's fingers, which use more than 4, skin differently.
// RigStudio's own reader reads all 8 and would call the file perfect.
TEST(GltfThree, ThreeSeesWhatAnEngineSeesWhereRigStudiosOwnReaderDoesNot) {
    const Exported e = export_posed(bundled_sample("biped"), "+Z", 8);
    const test::ThreeResult three = test::skin_with_three(e.file);
    ASSERT_TRUE(three.ran) << three.problem;
    EXPECT_GT(max_distance(three.positions, e.posed), 1e-4f * e.height);
}
