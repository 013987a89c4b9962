// Poses by name: capture -> JSON -> resolve is exact; bad poses are errors naming the problem;
// the project keeps the current pose and the pose library (thumbnails included).
#include "core/base/base64.h"
#include "core/base/input_error.h"
#include "core/pose/named_pose.h"
#include "core/pose/pose_file.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/test_support.h"

using namespace rs;

namespace {

Rig biped_rig() { return build_scene_rig(open_scene(bundled_sample("biped"))).result.rig; }

std::string error_of(const Rig& rig, const std::string& text) {
    try {
        resolve_pose(rig, named_pose_from_json(parse_json(text, "p.json"), "p.json"), "p.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(NamedPose, CaptureKeepsOnlyWhatDiffersFromRest) {
    const Rig rig = biped_rig();
    RigPose pose = rest_pose(rig);
    EXPECT_TRUE(capture_pose(rig, pose).controls.empty());
    const int foot = rig.find_control("L_legIk_ctrl");
    ASSERT_GE(foot, 0);
    pose.channels[foot].translate = {0.0f, 0.1f, 0.02f};
    pose.attributes[rig.find_attribute(foot, "footRoll")] = 25.0f;
    const NamedPose named = capture_pose(rig, pose);
    ASSERT_EQ(named.controls.size(), 1u);
    EXPECT_EQ(named.controls.at("L_legIk_ctrl").translate, glm::vec3(0.0f, 0.1f, 0.02f));
    EXPECT_EQ(named.controls.at("L_legIk_ctrl").attributes.at("footRoll"), 25.0f);
}

TEST(NamedPose, SaveAndLoadIsExact) {
    const Rig rig = biped_rig();
    RigPose pose = rest_pose(rig);
    for (size_t c = 0; c < rig.controls.size(); c += 3) pose.channels[c].rotate = {float(c) * 0.37f, -1.1f, 0.3f};
    for (size_t a = 0; a < rig.attributes.size(); a += 2)
        pose.attributes[a] = 0.3f * rig.attributes[a].min + 0.7f * rig.attributes[a].max;
    const std::string path = test::temp_dir() + "/pose.json";
    save_pose(rig, pose, path);
    const RigPose back = load_pose(rig, path);
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        EXPECT_EQ(back.channels[c].rotate, pose.channels[c].rotate) << rig.controls[c].name;
        EXPECT_EQ(back.channels[c].translate, pose.channels[c].translate);
    }
    EXPECT_EQ(back.attributes, pose.attributes);
}

TEST(NamedPose, BadPosesNameTheProblem) {
    const Rig rig = biped_rig();
    EXPECT_EQ(error_of(rig, R"({"controls": {"L_nope_ctrl": {}}})"), "p.json: the rig has no control 'L_nope_ctrl'");
    EXPECT_EQ(error_of(rig, R"({"controls": {"L_legIk_ctrl": {"attributes": {"wobble": 1}}}})"),
              "p.json: control 'L_legIk_ctrl' has no attribute 'wobble'");
    EXPECT_NE(error_of(rig, R"({"controls": {"L_legIk_ctrl": {"attributes": {"footRoll": 900}}}})").find("'L_legIk_ctrl.footRoll' must be a number from"),
              std::string::npos);
    EXPECT_EQ(error_of(rig, R"({"controls": {"L_legIk_ctrl": {"rotate": [1, 2]}}})"), "p.json: 'L_legIk_ctrl' rotate must be an array of 3 numbers");
    EXPECT_EQ(error_of(rig, R"({"pose": {}})"), "p.json: not a pose (no \"controls\" object)");
}

TEST(Base64, RoundTripsEveryLengthAndRejectsJunk) {
    std::string bytes;
    for (int n = 0; n < 40; ++n) {
        EXPECT_EQ(base64_decode(base64_encode(bytes)), bytes) << n;
        bytes += char(n * 37 + 11);
    }
    EXPECT_EQ(base64_encode("Man"), "TWFu");
    EXPECT_EQ(base64_encode("Ma"), "TWE=");
    EXPECT_FALSE(base64_decode("TWF").has_value());
    EXPECT_FALSE(base64_decode("TW=u").has_value());
    EXPECT_FALSE(base64_decode("TW!u").has_value());
}

TEST(Project, StoresTheCurrentPoseAndThePoseLibrary) {
    Scene scene = open_scene(bundled_sample("biped"));
    scene.project.pose.controls["L_legIk_ctrl"].translate = {0.0f, 0.12f, 0.0f};
    scene.project.pose.controls["L_legIk_ctrl"].attributes["footRoll"] = 30.0f;
    LibraryPose wave{"wave", {}, std::string("\x89PNG\r\n\x1a\n\0\1", 10)};
    wave.pose.controls["L_shoulderFk_ctrl"].rotate = {0.0f, -40.0f, 10.0f};
    scene.project.library = {wave, LibraryPose{"rest", {}, ""}};
    const std::string dir = test::temp_dir();
    save_project(scene.project, dir + "/a.rig.json");
    const Project back = load_project(dir + "/a.rig.json");
    EXPECT_EQ(back.pose.controls.at("L_legIk_ctrl").translate, glm::vec3(0.0f, 0.12f, 0.0f));
    EXPECT_EQ(back.pose.controls.at("L_legIk_ctrl").attributes.at("footRoll"), 30.0f);
    ASSERT_EQ(back.library.size(), 2u);
    EXPECT_EQ(back.library[0].name, "wave");
    EXPECT_EQ(back.library[0].thumbnail_png, wave.thumbnail_png);
    EXPECT_EQ(back.library[0].pose.controls.at("L_shoulderFk_ctrl").rotate, glm::vec3(0.0f, -40.0f, 10.0f));
    EXPECT_TRUE(back.library[1].pose.controls.empty());
    save_project(back, dir + "/b.rig.json");
    EXPECT_EQ(test::read_file(dir + "/a.rig.json"), test::read_file(dir + "/b.rig.json"));
}
