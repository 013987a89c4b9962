// The skeletons the weights are scored on. NAME.skel.json must lie on its mesh: its heads where
// NAME.joints.json (the bind-pose joint positions in the mesh's frame, which the fit is scored
// on) and NAME.glb's own skin put them. And bones read from any skinned glTF file
// (weight_case_bones, for characters from elsewhere) follow the shared skeletons' convention.
#include "core/io/gltf_load.h"
#include "core/base/json_util.h"
#include "core/skin/weights_files.h"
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

// The bone of each name.
std::map<std::string, const Bone*> by_name(const std::vector<Bone>& bones) {
    std::map<std::string, const Bone*> out;
    for (const Bone& b : bones) out[b.name] = &b;
    return out;
}

// A bone's parent's name, empty for a root.
std::string parent_name(const std::vector<Bone>& bones, const Bone& b) {
    return b.parent >= 0 ? bones[size_t(b.parent)].name : std::string();
}

float skeleton_size(const std::vector<Bone>& bones) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Bone& b : bones) lo = glm::min(lo, b.head), hi = glm::max(hi, b.head);
    return glm::length(hi - lo);
}

}  // namespace

TEST(WeightCases, SharedSkeletonsLieOnTheirMeshesBindPose) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    int moved_count = 0;
    for (const test::WeightReference& r : test::weight_references()) {
        SCOPED_TRACE(r.name);
        glm::vec3 moved;
        const std::vector<Bone> registered = test::registered_skeleton(r.name, &moved);
        const std::vector<Bone> from_skin = test::weight_case_bones(read_gltf_skin(test::shared_asset(std::string(r.name) + ".glb")));
        const std::map<std::string, glm::vec3> recorded = recorded_joints(r.name);
        const float tol = 1e-5f * skeleton_size(registered);
        ASSERT_EQ(from_skin.size(), registered.size());
        float worst_registered = 0.0f, worst_skin = 0.0f;
        for (const Bone& b : registered) {
            ASSERT_EQ(recorded.count(b.name), 1u) << b.name;
            worst_registered = std::max(worst_registered, glm::length(b.head - recorded.at(b.name)));
        }
        for (const Bone& b : from_skin) {
            ASSERT_EQ(recorded.count(b.name), 1u) << b.name;
            worst_skin = std::max(worst_skin, glm::length(b.head - recorded.at(b.name)));
        }
        moved_count += glm::length(moved) > 0.0f;
        std::cout << r.name << ": moved by " << glm::length(moved) << ", heads off the recorded joints by at most "
                  << worst_registered << " (the skin's " << worst_skin << ")\n";
        EXPECT_LE(worst_registered, tol);
        EXPECT_LE(worst_skin, tol);
    }
    EXPECT_LE(moved_count, 1);  // today one: ShibaInu's, 0.062 behind its mesh
}

TEST(WeightCases, BonesReadFromASkinFollowTheSharedSkeletonsConvention) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    size_t same = 0, deforming = 0;
    for (const test::WeightReference& r : test::weight_references()) {
        SCOPED_TRACE(r.name);
        const std::vector<Bone> shared = test::registered_skeleton(r.name);
        const std::vector<Bone> ours = test::weight_case_bones(read_gltf_skin(test::shared_asset(std::string(r.name) + ".glb")));
        ASSERT_EQ(ours.size(), shared.size());
        const std::map<std::string, const Bone*> mine = by_name(ours);
        const float tol = 1e-4f * skeleton_size(shared);
        size_t here = 0, here_deforming = 0;
        for (const Bone& b : shared) {
            ASSERT_EQ(mine.count(b.name), 1u) << b.name;
            const Bone& o = *mine.at(b.name);
            EXPECT_EQ(parent_name(ours, o), parent_name(shared, b)) << b.name;
            EXPECT_EQ(o.deform, b.deform) << b.name;
            if (!b.deform) continue;
            ++here_deforming;
            here += glm::length(o.tail - b.tail) <= tol;
        }
        std::cout << r.name << ": " << here << " of " << here_deforming << " deforming bones end where the shared skeleton's do\n";
        // Each character mostly alike; the rest are bones with several children (a back with
        // legs and a tail) and leaves, which the shared files' tool aimed its own way.
        EXPECT_GE(double(here), 0.8 * double(here_deforming));
        same += here, deforming += here_deforming;
    }
    EXPECT_GE(double(same), 0.9 * double(deforming));  // 430 of 455 today
}

// NAME.glb's skin as read_gltf_skin reads it is NAME.artist.json's weights, vertex for vertex:
// ModularMen and the platformer Character are pieces with a skin each (four skins over the same
// joints), all of which are read (with only the first, most of their vertices were unweighted).
TEST(WeightCases, TheSkinReadFromAGlbIsTheArtistsWeights) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    for (const test::WeightReference& r : test::weight_references()) {
        SCOPED_TRACE(r.name);
        const test::WeightCase from_glb = test::weight_case_from_gltf(test::shared_asset(std::string(r.name) + ".glb"));
        const auto artist = load_weights_by_name(test::shared_asset(std::string(r.name) + ".artist.json"));
        ASSERT_EQ(from_glb.artist.size(), artist.size());
        size_t unweighted = 0;
        for (const auto& v : from_glb.artist) unweighted += v.empty();
        EXPECT_EQ(unweighted, 0u);
        const double l1 = mean_l1_distance(from_glb.artist, artist);
        std::cout << r.name << ": L1 " << l1 << " between the .glb's skin and the artist's file\n";
        EXPECT_LT(l1, 1e-4);
    }
}
