// FBX and Collada through the command line: the round trip (import FBX, build, export glTF, the
// Khronos validator clean) and bad files (exit 1, one line naming the file, Assimp's reason).
#include "core/base/json_util.h"
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "support/exchange_samples.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using namespace rs;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

}  // namespace

TEST(CliAssimp, FbxBuildsAndExportsAValidGltf) {
    RS_REQUIRE_SHARED_ASSET(fbx, "exchange/CesiumMan.fbx");
    const std::string dir = test::temp_dir(), out = dir + "/cesium.glb";
    const auto r = test::run_rigstudio("build " + q(fbx) + " --report " + q(dir + "/report.json") + " --out " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("built biped rig"), std::string::npos) << r.out;
    RS_EXPECT_VALID_GLTF(out);
    // The export carries the FBX's mesh as RigStudio read it: its 14,016 corners, in metres.
    const Mesh in = load_mesh(fbx), back = load_mesh(out);
    ASSERT_EQ(back.vertex_count(), in.vertex_count());
    EXPECT_EQ(back.vertex_count(), 14016u);
    float worst = 0.0f;
    for (size_t v = 0; v < in.vertex_count(); ++v) worst = std::max(worst, glm::distance(in.positions[v], back.positions[v]));
    EXPECT_LE(worst, 1e-6f);
    const GltfSkin skin = read_gltf_skin(out);
    EXPECT_EQ(skin.weights.vertex_count(), 14016u);
    EXPECT_GT(skin.names.size(), 19u);  // RigStudio's rig, not the file's 19 bones
}

TEST(CliAssimp, ColladaWidgetsFromTheCommandLine) {
    // The quad in centimetres, Z up: in RigStudio it stands from y = 0.05 to 0.25 m, and the
    // template placed in its bounds stays inside them, the root on its floor.
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/quad.dae", test::collada_quad("0.01", "Z_UP"));
    const auto r = test::run_rigstudio("widgets " + q(dir + "/quad.dae") + " --no-fit --out " + q(dir + "/w.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json w = parse_json(test::read_file(dir + "/w.json"), "w.json");
    ASSERT_GT(w["widgets"].size(), 10u);
    EXPECT_NEAR(w["widgets"][0]["position"][1].get<float>(), 0.05f, 1e-6f);
    for (const json& widget : w["widgets"]) {
        EXPECT_GE(widget["position"][1].get<float>(), 0.05f - 1e-6f) << widget["name"];
        EXPECT_LE(widget["position"][1].get<float>(), 0.25f + 1e-6f) << widget["name"];
    }
}

TEST(CliAssimp, BadFilesAreOneLineNamingTheFileWithAssimpsReason) {
    const std::string dir = test::temp_dir();
    const std::string fbx = test::fbx_quad({});
    test::write_file(dir + "/cut.fbx", fbx.substr(0, fbx.size() / 2));
    test::write_file(dir + "/bad.dae", "<COLLADA version=\"1.4.1\"><asset>");
    test::write_file(dir + "/junk.3ds", std::string(64, '\x4d'));
    for (const char* file : {"cut.fbx", "bad.dae", "junk.3ds"}) {
        SCOPED_TRACE(file);
        const std::string path = dir + "/" + file;
        const auto r = test::run_rigstudio("widgets " + q(path) + " --out " + q(dir + "/w.json"));
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.err.rfind("rigstudio: " + path + ": not a readable ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(" file ("), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir + "/w.json"));
    }
}
