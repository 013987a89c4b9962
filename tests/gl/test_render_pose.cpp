// `rigstudio render --pose`: the mesh is skinned on the GPU into the pose. The lowered arm's
// skin is drawn where the rig puts the forearm, and no longer where it was at rest.
#include "core/pose/pose_file.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "render/camera.h"
#include "support/png_image.h"
#include "support/test_support.h"

using namespace rs;

TEST(RenderPose, GpuSkinnedArmFollowsTheRig) {
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/pose.json", R"({"controls": {"L_shoulderFk_ctrl": {"rotate": [0, -40, 0]}}})");
    const auto r = test::run_rigstudio("render '" + bundled_sample("biped") + "' --pose '" + dir + "/pose.json' --view front --size 800x800 --out '" + dir + "/posed.png'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const test::PngImage png = test::load_png(dir + "/posed.png");
    ASSERT_EQ(png.w, 800);

    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    RigState rest, posed;
    rest.resize(rig);
    posed.resize(rig);
    evaluate(rig, rest_pose(rig), rest);
    evaluate(rig, load_pose(rig, dir + "/pose.json"), posed);
    Camera cam;
    cam.set_view(View::Front);
    cam.frame(scene.bounds);
    auto forearm_pixel = [&](const RigState& s) {
        const glm::vec3 e(joint_world(rig, s, rig.skeleton.find("L_elbow_jnt"))[3]);
        const glm::vec3 w(joint_world(rig, s, rig.skeleton.find("L_wrist_jnt"))[3]);
        const glm::vec3 p = cam.project(glm::mix(e, w, 0.4f), 800, 800);
        return glm::ivec2(int(p.x), int(p.y) + 4);  // beside the bone line drawn through the joints
    };
    const glm::ivec2 was = forearm_pixel(rest), now = forearm_pixel(posed);
    ASSERT_GT(glm::length(glm::vec2(was - now)), 30.0f) << "the pose should move the forearm well away";
    const glm::ivec3 background(51, 54, 59);
    const auto differs = [&](glm::ivec3 c) { return std::abs(c.r - background.r) + std::abs(c.g - background.g) + std::abs(c.b - background.b); };
    EXPECT_GT(differs(png.at(now.x, now.y)), 60) << "no skin where the posed forearm is";
    EXPECT_LT(differs(png.at(was.x, was.y)), 12) << "skin left behind where the forearm was";
}

TEST(RenderPose, BadPoseFilesAreReported) {
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/a.json", R"({"controls": {"L_tentacle_ctrl": {"rotate": [0, 0, 0]}}})");
    test::write_file(dir + "/b.json", R"({"controls": {"L_legIk_ctrl": {"attributes": {"footRoll": 400}}}})");
    const auto a = test::run_rigstudio("render '" + bundled_sample("biped") + "' --pose '" + dir + "/a.json' --out '" + dir + "/x.png'");
    EXPECT_EQ(a.exit_code, 1);
    EXPECT_NE(a.err.find("no control 'L_tentacle_ctrl'"), std::string::npos) << a.err;
    const auto b = test::run_rigstudio("render '" + bundled_sample("biped") + "' --pose '" + dir + "/b.json' --out '" + dir + "/x.png'");
    EXPECT_EQ(b.exit_code, 1);
    EXPECT_NE(b.err.find("'L_legIk_ctrl.footRoll' must be a number from"), std::string::npos) << b.err;
}
