// `rigstudio export` and `rigstudio build --out`: the file, the printed report, bad input (one
// line naming the file, exit 1, no output file), a write failing midway, and reopening.
#include "core/base/json_util.h"
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <filesystem>
#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace rs;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

size_t line_count(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

// A project of the biped with a current pose and two library poses, saved in `dir`.
std::string biped_project(const std::string& dir) {
    Scene scene = open_scene(bundled_sample("biped"));
    NamedPose wave, crouch;
    wave.controls["R_shoulderFk_ctrl"].rotate = {0, 0, -70};
    crouch.controls["C_body_ctrl"].translate = {0.0f, -0.2f, 0.0f};
    scene.project.pose = wave;
    scene.project.library = {{"wave", wave, ""}, {"crouch", crouch, ""}};
    const std::string path = dir + "/biped.rig.json";
    save_project(scene.project, path);
    return path;
}

}  // namespace

TEST(CliExport, ExportsAProjectWithClipsAndPrintsTheReport) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir), out = dir + "/biped.gltf";
    const auto r = test::run_rigstudio("export " + q(project) + " --poses-as-animations --influences 8 --out " + q(out) +
                                       " --report " + q(dir + "/report.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("travels: the mesh (18972 vertices"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2 poses as one-key animations"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("stays in RigStudio: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("flag: "), std::string::npos) << r.out;  // 8 influences: engines reading only JOINTS_0
    const json report = parse_json(test::read_file(dir + "/report.json"), "report.json");
    EXPECT_EQ(report["travels"]["joints"], 60);
    EXPECT_EQ(report["travels"]["influences"], 8);
    EXPECT_EQ(report["travels"]["clips"], json::array({"wave", "crouch"}));
    EXPECT_EQ(report["bytes"].get<size_t>(), fs::file_size(out));
    RS_EXPECT_VALID_GLTF(out);
    const GltfSkin skin = read_gltf_skin(out);
    EXPECT_EQ(skin.names.size(), 60u);
    EXPECT_EQ(skin.weights.slots, 8);
    ASSERT_EQ(skin.clips.size(), 2u);
    EXPECT_EQ(skin.clips[1].name, "crouch");
}

TEST(CliExport, PoseFileAndRestChooseWhatTheNodesCarry) {
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/pose.json", R"({"controls": {"L_elbowFk_ctrl": {"rotate": [0, 0, 80]}}})");
    const std::string mesh = bundled_sample("biped");
    ASSERT_EQ(test::run_rigstudio("export " + q(mesh) + " --pose " + q(dir + "/pose.json") + " --out " + q(dir + "/posed.glb")).exit_code, 0);
    ASSERT_EQ(test::run_rigstudio("export " + q(mesh) + " --pose " + q(dir + "/pose.json") + " --rest --out " + q(dir + "/rest.glb")).exit_code, 0);
    const GltfSkin posed = read_gltf_skin(dir + "/posed.glb"), rest = read_gltf_skin(dir + "/rest.glb");
    const int elbow = int(std::find(posed.names.begin(), posed.names.end(), "L_elbow_jnt") - posed.names.begin());
    ASSERT_LT(elbow, int(posed.names.size()));
    // The elbow's rotation relative to its rest: 80 degrees in the pose, none with --rest.
    const float bent = glm::degrees(glm::angle(posed.nodes[elbow].rotation * glm::inverse(rest.nodes[elbow].rotation)));
    EXPECT_NEAR(bent, 80.0f, 0.01f);
    // The pose travels in the extras either way, so reopening either file restores it.
    EXPECT_EQ(open_scene(dir + "/rest.glb").project.pose.controls.at("L_elbowFk_ctrl").rotate, glm::vec3(0, 0, 80));
    RS_EXPECT_VALID_GLTF(dir + "/posed.glb");
}

TEST(CliExport, BuildOutExportsRightAfterTheBuild) {
    const std::string dir = test::temp_dir();
    const auto r = test::run_rigstudio("build " + q(bundled_sample("quadruped")) + " --out " + q(dir + "/q.glb"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("built quadruped rig"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("travels: "), std::string::npos) << r.out;
    const GltfSkin skin = read_gltf_skin(dir + "/q.glb");
    EXPECT_EQ(skin.weights.vertex_count(), 18346u);
    RS_EXPECT_VALID_GLTF(dir + "/q.glb");
}

TEST(CliExport, ReopenedExportGivesTheProjectsWidgets) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir), out = dir + "/b.glb";
    ASSERT_EQ(test::run_rigstudio("export " + q(project) + " --out " + q(out)).exit_code, 0);
    ASSERT_EQ(test::run_rigstudio("widgets " + q(project) + " --out " + q(dir + "/from_project.json")).exit_code, 0);
    ASSERT_EQ(test::run_rigstudio("widgets " + q(out) + " --out " + q(dir + "/from_export.json")).exit_code, 0);
    EXPECT_EQ(test::read_file(dir + "/from_export.json"), test::read_file(dir + "/from_project.json"));
    // And exporting the export again gives the same rig.
    const auto again = test::run_rigstudio("export " + q(out) + " --out " + q(dir + "/again.glb"));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_gltf_skin(dir + "/again.glb").inverse_bind, read_gltf_skin(out).inverse_bind);
}

TEST(CliExport, BadInputIsOneLineNamingTheFileAndLeavesNoOutput) {
    const std::string dir = test::temp_dir();
    const std::string out = dir + "/out.glb";
    struct Case {
        std::string args, names;
    };
    test::write_file(dir + "/bad_pose.json", R"({"controls": {"L_nope_ctrl": {"rotate": [0, 0, 1]}}})");
    test::write_file(dir + "/broken.glb", "glTF broken");
    const Case cases[] = {
        {q(dir + "/missing.glb"), dir + "/missing.glb"},
        {q(dir + "/broken.glb"), dir + "/broken.glb"},
        {q(bundled_sample("biped")) + " --pose " + q(dir + "/bad_pose.json"), "L_nope_ctrl"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const auto r = test::run_rigstudio("export " + c.args + " --out " + q(out));
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_EQ(line_count(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
    // Into a missing directory: the message names the output, nothing is created.
    const auto r = test::run_rigstudio("export " + q(bundled_sample("quadruped")) + " --out " + q(dir + "/nowhere/out.glb"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.find("rigstudio: " + dir + "/nowhere/out.glb: "), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/nowhere"));
    // Usage errors.
    EXPECT_EQ(test::run_rigstudio("export " + q(bundled_sample("biped")) + " --out " + q(dir + "/x.obj")).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("export " + q(bundled_sample("biped")) + " --influences 5 --out " + q(out)).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("export " + q(bundled_sample("biped"))).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("build " + q(bundled_sample("biped")) + " --out " + q(dir + "/x.obj")).exit_code, 2);
}

TEST(CliExport, AWriteFailingMidwayKeepsTheOldFileAndLeavesNoTemporary) {
    const std::string dir = test::temp_dir();
    const std::string out = dir + "/old.glb";
    test::write_file(out, "the old export");
    // A 64 KiB file size limit: the 1 MB write fails part way (EFBIG; SIGXFSZ ignored so the
    // write returns the error instead of killing the process).
    const std::string cmd = "trap '' XFSZ; ulimit -f 64; exec '" RIGSTUDIO_BINARY "' export " + q(bundled_sample("biped")) +
                            " --out " + q(out) + " >" + q(dir + "/stdout") + " 2>" + q(dir + "/stderr");
    test::write_file(dir + "/limited.sh", cmd + "\n");
    const int status = std::system(("bash " + q(dir + "/limited.sh")).c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1) << test::read_file(dir + "/stderr");
    const std::string err = test::read_file(dir + "/stderr");
    EXPECT_EQ(err.find("rigstudio: " + out + ": "), 0u) << err;
    EXPECT_EQ(test::read_file(out), "the old export");
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) files += entry.path().filename().string().starts_with("old.glb");
    EXPECT_EQ(files, 1u);  // no old.glb.tmp-PID left behind
}
