// `rigstudio pose`: a pose file applied to a saved biped project headless. The output project
// reloads with the pose as its current pose, and the joints it evaluates to are where the pose
// puts them: the raised left foot IK lifts the left foot, --mirror lifts the right one,
// --blend goes part of the way from the project's current pose. Bad pose files exit 1 with
// one line naming the problem, and write nothing.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "support/test_support.h"

#include <cstdlib>
#include <filesystem>

using namespace rs;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// A saved biped project in a fresh directory.
std::string biped_project(const std::string& dir) {
    const auto r = test::run_rigstudio("build " + quoted(bundled_sample("biped")) + " --save " + quoted(dir + "/b.rig.json"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir + "/b.rig.json";
}

struct Evaluated {
    Scene scene;
    Rig rig;
    RigState rest, posed;
    glm::vec3 joint_motion(const std::string& joint) const {
        const int j = rig.skeleton.find(joint);
        EXPECT_GE(j, 0) << joint;
        return glm::vec3(joint_world(rig, posed, j)[3]) - glm::vec3(joint_world(rig, rest, j)[3]);
    }
};

// Opens a project the way the app does and evaluates its current pose.
Evaluated evaluate_project(const std::string& path) {
    Evaluated e{open_scene(path), {}, {}, {}};
    e.rig = build_scene_rig(e.scene).result.rig;
    e.rest.resize(e.rig);
    e.posed.resize(e.rig);
    evaluate(e.rig, rest_pose(e.rig), e.rest);
    evaluate(e.rig, resolve_pose(e.rig, e.scene.project.pose, path), e.posed);
    return e;
}

constexpr const char* kFootUp = R"({"controls": {"L_legIk_ctrl": {"translate": [0, 0.1, 0], "attributes": {"footRoll": 10}}}})";

}  // namespace

TEST(CliPose, PoseFileBecomesTheProjectsCurrentPose) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/up.json", kFootUp);
    std::filesystem::create_directories(dir + "/out");
    const auto r = test::run_rigstudio("pose " + quoted(project) + " --pose " + quoted(dir + "/up.json") + " --out " + quoted(dir + "/out/p.rig.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("posed 1 controls (1 attributes)"), std::string::npos) << r.out;

    const Evaluated e = evaluate_project(dir + "/out/p.rig.json");  // the mesh path resolves from out/
    ASSERT_EQ(e.scene.project.pose.controls.size(), 1u);
    const NamedControlPose& foot = e.scene.project.pose.controls.at("L_legIk_ctrl");
    EXPECT_EQ(foot.translate, glm::vec3(0.0f, 0.1f, 0.0f));
    EXPECT_EQ(foot.attributes.at("footRoll"), 10.0f);
    // The foot rolls about the ball (footRoll 10): the ball rises with the IK control, the
    // ankle higher still as the heel lifts.
    const glm::vec3 left = e.joint_motion("L_ball_jnt"), right = e.joint_motion("R_ball_jnt");
    EXPECT_NEAR(left.y, 0.1f, 1e-4f);
    EXPECT_NEAR(left.x, 0.0f, 1e-4f);
    EXPECT_GT(e.joint_motion("L_ankle_jnt").y, 0.11f);
    EXPECT_LT(glm::length(right), 1e-6f);
    EXPECT_LT(glm::length(e.joint_motion("R_ankle_jnt")), 1e-6f);
    EXPECT_EQ(e.scene.project.widgets.size(), 76u);
}

TEST(CliPose, MirrorPutsTheMotionOnTheRightSide) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/up.json", kFootUp);
    const auto r = test::run_rigstudio("pose " + quoted(project) + " --pose " + quoted(dir + "/up.json") + " --mirror --out " + quoted(dir + "/m.rig.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Evaluated e = evaluate_project(dir + "/m.rig.json");
    EXPECT_EQ(e.scene.project.pose.controls.count("L_legIk_ctrl"), 0u);
    EXPECT_EQ(e.scene.project.pose.controls.at("R_legIk_ctrl").attributes.at("footRoll"), 10.0f);
    const glm::vec3 left = e.joint_motion("L_ankle_jnt"), right = e.joint_motion("R_ball_jnt");
    EXPECT_NEAR(right.y, 0.1f, 1e-4f);
    EXPECT_NEAR(right.x, 0.0f, 1e-4f);
    EXPECT_GT(e.joint_motion("R_ankle_jnt").y, 0.11f);
    EXPECT_LT(glm::length(left), 1e-6f);
}

TEST(CliPose, BlendGoesPartOfTheWayFromTheCurrentPose) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/up.json", kFootUp);
    test::write_file(dir + "/rest.json", R"({"controls": {}})");
    ASSERT_EQ(test::run_rigstudio("pose " + quoted(bundled_sample("biped")) + " --pose " + quoted(dir + "/up.json") + " --out " + quoted(dir + "/up.rig.json")).exit_code, 0)
        << "a mesh is accepted as well as a project";
    const auto r = test::run_rigstudio("pose " + quoted(dir + "/up.rig.json") + " --pose " + quoted(dir + "/rest.json") + " --blend 25 --out " + quoted(dir + "/b.rig.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Evaluated e = evaluate_project(dir + "/b.rig.json");
    const NamedControlPose& foot = e.scene.project.pose.controls.at("L_legIk_ctrl");
    EXPECT_NEAR(foot.translate.y, 0.075f, 1e-6f);
    EXPECT_NEAR(foot.attributes.at("footRoll"), 7.5f, 1e-5f);
    EXPECT_NEAR(e.joint_motion("L_ball_jnt").y, 0.075f, 1e-4f);
    EXPECT_EQ(test::run_rigstudio("pose " + quoted(project) + " --pose " + quoted(dir + "/up.json") + " --blend 120 --out " + quoted(dir + "/x.rig.json")).exit_code, 2);
}

TEST(CliPose, BadPoseFilesExitOneNamingTheProblemAndWriteNothing) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    const std::pair<const char*, const char*> cases[] = {
        {R"({"controls": {"L_tentacle_ctrl": {"rotate": [0, 0, 0]}}})", "no control 'L_tentacle_ctrl'"},
        {R"({"controls": {"L_legIk_ctrl": {"attributes": {"wobble": 1}}}})", "control 'L_legIk_ctrl' has no attribute 'wobble'"},
        {R"({"controls": {"L_legIk_ctrl": {"attributes": {"footRoll": 400}}}})", "'L_legIk_ctrl.footRoll' must be a number from"},
        {R"({"controls": )", "bad.json"},
    };
    for (const auto& [text, message] : cases) {
        test::write_file(dir + "/bad.json", text);
        const auto r = test::run_rigstudio("pose " + quoted(project) + " --pose " + quoted(dir + "/bad.json") + " --out " + quoted(dir + "/o.rig.json"));
        EXPECT_EQ(r.exit_code, 1) << text;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/o.rig.json")) << text;
    }
    EXPECT_EQ(test::run_rigstudio("pose " + quoted(project) + " --out " + quoted(dir + "/o.rig.json")).exit_code, 2);
}

TEST(CliPose, AddToLibraryKeepsThePoseWithAThumbnail) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/up.json", kFootUp);
    const std::string args = "pose " + quoted(project) + " --pose " + quoted(dir + "/up.json") + " --add-to-library 'foot up'";
    const auto r = test::run_rigstudio(args + " --out " + quoted(dir + "/l.rig.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("(pose library: 1 poses)"), std::string::npos) << r.out;
    const Project p = load_project(dir + "/l.rig.json");
    ASSERT_EQ(p.library.size(), 1u);
    EXPECT_EQ(p.library[0].name, "foot up");
    EXPECT_EQ(p.library[0].pose.controls.at("L_legIk_ctrl").translate, glm::vec3(0.0f, 0.1f, 0.0f));
    EXPECT_EQ(p.library[0].thumbnail_png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << r.err;

    // Again on the output, under the same name: replaced, not added.
    const auto again = test::run_rigstudio("pose " + quoted(dir + "/l.rig.json") + " --pose " + quoted(dir + "/up.json") +
                                           " --mirror --add-to-library 'foot up' --out " + quoted(dir + "/l2.rig.json"));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    const Project p2 = load_project(dir + "/l2.rig.json");
    ASSERT_EQ(p2.library.size(), 1u);
    EXPECT_EQ(p2.library[0].pose.controls.count("R_legIk_ctrl"), 1u);

    // Without a display: the pose is kept without a thumbnail, and a note says so.
    const char* display = std::getenv("DISPLAY");
    const std::string saved = display ? display : "";
    unsetenv("DISPLAY");
    const auto headless = test::run_rigstudio(args + " --out " + quoted(dir + "/h.rig.json"));
    if (display) setenv("DISPLAY", saved.c_str(), 1);
    ASSERT_EQ(headless.exit_code, 0) << headless.err;
    EXPECT_NE(headless.err.find("saved without a thumbnail"), std::string::npos) << headless.err;
    const Project h = load_project(dir + "/h.rig.json");
    ASSERT_EQ(h.library.size(), 1u);
    EXPECT_TRUE(h.library[0].thumbnail_png.empty());
}
