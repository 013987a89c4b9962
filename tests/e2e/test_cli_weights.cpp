// `rigstudio weights`: bring your own skeleton, get the artist-file layout back.
#include "core/base/json_util.h"
#include "core/io/mesh_load.h"
#include "core/project/scene.h"
#include "core/skin/heat_weights.h"
#include "core/skin/weights_files.h"
#include "support/test_support.h"

#include <cmath>
#include <fstream>
#include <map>

using namespace rs;

TEST(CliWeights, WeightsEveryVertexForASharedSkeleton) {
    RS_REQUIRE_SHARED_ASSET(mesh, "CesiumMan.glb");
    RS_REQUIRE_SHARED_ASSET(skel, "CesiumMan.skel.json");
    const std::string dir = test::temp_dir();
    const auto r = test::run_rigstudio("weights '" + mesh + "' --skeleton '" + skel + "' --out '" + dir + "/w.json' --report '" + dir + "/r.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("weights 100%"), std::string::npos) << "progress on stderr";
    const json w = parse_json(test::read_file(dir + "/w.json"), "w.json");
    const json s = parse_json(test::read_file(skel), skel);
    ASSERT_EQ(w["bones"].size(), s["joints"].size());
    EXPECT_EQ(w["vertex_order"], "original");
    const Mesh m = load_mesh(mesh);
    ASSERT_EQ(w["weights"].size(), m.vertex_count());
    // The very weights the library call gives, vertex by vertex and bone by bone.
    const SkinWeights expected = compute_skin_weights(m, load_skeleton_bones(skel));
    for (size_t v = 0; v < m.vertex_count(); ++v) {
        std::map<int, double> file, lib;
        for (const json& pair : w["weights"][v]) file[pair[0].get<int>()] += pair[1].get<double>();
        for (int k = 0; k < expected.slots; ++k)
            if (expected.weights[v * expected.slots + k] > 0.0f) lib[expected.bones[v * expected.slots + k]] += expected.weights[v * expected.slots + k];
        ASSERT_EQ(file.size(), lib.size()) << "vertex " << v;
        for (const auto& [bone, weight] : lib) ASSERT_NEAR(file[bone], weight, 1e-6) << "vertex " << v << " bone " << bone;
    }
    for (const json& v : w["weights"]) {
        ASSERT_GE(v.size(), 1u);
        ASSERT_LE(v.size(), 4u);
        double sum = 0.0;
        for (const json& pair : v) {
            EXPECT_GE(pair[1].get<double>(), 0.0);
            EXPECT_TRUE(s["joints"][pair[0].get<int>()].value("deform", true));  // only deform bones
            sum += pair[1].get<double>();
        }
        ASSERT_NEAR(sum, 1.0, 1e-5);
    }
    const json rep = parse_json(test::read_file(dir + "/r.json"), "r.json");
    ASSERT_GE(rep["pieces"].size(), 1u);
    EXPECT_TRUE(rep["pieces"][0].contains("method"));
    EXPECT_EQ(rep["pieces"][0]["moves_with"], "");  // one piece, the whole body: blended
    EXPECT_TRUE(rep["timings_ms"].contains("load"));
}

TEST(CliWeights, TheReportNamesTheTreatedBones) {
    // Stegosaurus: a root from the ground up into the belly, and IK feet hung from it.
    RS_REQUIRE_SHARED_ASSET(mesh, "Quaternius_Stegosaurus.glb");
    RS_REQUIRE_SHARED_ASSET(skel, "Quaternius_Stegosaurus.skel.json");
    const std::string dir = test::temp_dir();
    const auto r = test::run_rigstudio("weights '" + mesh + "' --skeleton '" + skel + "' --out '" + dir + "/w.json' --report '" + dir + "/r.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json rep = parse_json(test::read_file(dir + "/r.json"), "r.json");
    std::map<std::string, std::string> treated;
    for (const json& t : rep["bones_treated"]) treated[t["bone"].get<std::string>()] += t["treatment"].get<std::string>() + "; ";
    EXPECT_NE(treated["root"].find("no heat"), std::string::npos) << treated["root"];
    EXPECT_NE(treated["BackFoot.L"].find("re-aimed"), std::string::npos) << treated["BackFoot.L"];
    // The body above it heats: only through a branch to its hips' head, besides its own bone.
    EXPECT_EQ(treated["Body"], "heats also through a branch to Hips's head; ") << treated["Body"];
    // The root heats nothing: no vertex has weight on it.
    const json w = parse_json(test::read_file(dir + "/w.json"), "w.json");
    for (const json& v : w["weights"])
        for (const json& pair : v) ASSERT_NE(w["bones"][pair[0].get<int>()].get<std::string>(), "root");
}

TEST(CliWeights, BadSkeletonAndUsage) {
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/s.json", R"({"joints":[{"name":"a","head":[0,0,0],"tail":[0,"x",0]}]})");
    const auto r = test::run_rigstudio("weights '" + bundled_sample("biped") + "' --skeleton '" + dir + "/s.json' --out '" + dir + "/w.json'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("s.json: joint 'a' tail"), std::string::npos) << r.err;
    EXPECT_FALSE(std::ifstream(dir + "/w.json").good());
    EXPECT_EQ(test::run_rigstudio("weights '" + bundled_sample("biped") + "' --skeleton x --out y --influences 5").exit_code, 2);
}
