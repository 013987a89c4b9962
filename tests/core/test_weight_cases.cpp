// The skeletons the weights are scored on. Bones read from any skinned glTF file
// (weight_case_bones, for characters from elsewhere) lie where NAME.joints.json (the bind-pose
// joint positions in the mesh's frame, which the fit is scored on) puts them.
#include "core/io/gltf_load.h"
#include "core/base/json_util.h"
#include "support/test_support.h"
#include "support/weight_references.h"

#include <iostream>
#include <map>

using namespace rs;

namespace {

// NAME.joints.json's `position` per joint name.
std::map<std::string, glm::vec3> recorded_joints(const std::string& name) {
    const std::string path = test::shared_asset(name + ".joints.json");
    const json j = parse_json(test::read_file(path), path);
    std::map<std::string, glm::vec3> out;
    for (const json& joint : j["joints"]) {
        const json& p = joint["position"];
        out[joint["name"].get<std::string>()] = glm::vec3(p[0].get<float>(), p[1].get<float>(), p[2].get<float>());
    }
    return out;
}

float skeleton_size(const std::vector<Bone>& bones) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Bone& b : bones) lo = glm::min(lo, b.head), hi = glm::max(hi, b.head);
    return glm::length(hi - lo);
}

}  // namespace

TEST(WeightCases, BonesReadFromASkinLieOnTheRecordedJoints) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    for (const test::WeightReference& r : test::weight_references()) {
        SCOPED_TRACE(r.name);
        const std::vector<Bone> from_skin = test::weight_case_bones(read_gltf_skin(test::shared_asset(std::string(r.name) + ".glb")));
        const std::map<std::string, glm::vec3> recorded = recorded_joints(r.name);
        float worst = 0.0f;
        for (const Bone& b : from_skin) {
            ASSERT_EQ(recorded.count(b.name), 1u) << b.name;
            worst = std::max(worst, glm::length(b.head - recorded.at(b.name)));
        }
        std::cout << r.name << ": heads off the recorded joints by at most " << worst << "\n";
        EXPECT_LE(worst, 1e-5f * skeleton_size(from_skin));
    }
}
