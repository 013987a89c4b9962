// `rigstudio render --explain CONTROL` (issue #14, for slides): the teaching overlay drawn
// off-screen where the evaluated rig puts it, in its colours, with the numbers printed as the
// rig's own; a stretched arm shows the reach beyond C in the stretch colour; --teach-off
// stretch shows it at rest length; a bad control or mechanism is one line, exit 1 or 2.
#include "core/pose/pose_file.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/teach/explain.h"
#include "core/teach/teach_switches.h"
#include "render/camera.h"
#include "render/teach_overlay.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <filesystem>

using namespace rs;

namespace {

constexpr int kW = 1000, kH = 1000;

// Pixels within `radius` of `at` near the colour (each channel within 40).
int pixels_of(const test::PngImage& png, glm::vec2 at, int radius, glm::vec4 colour) {
    const glm::ivec3 want(glm::vec3(colour) * 255.0f);
    int n = 0;
    for (int y = int(at.y) - radius; y <= int(at.y) + radius; ++y)
        for (int x = int(at.x) - radius; x <= int(at.x) + radius; ++x) {
            if (x < 0 || y < 0 || x >= png.w || y >= png.h) continue;
            const glm::ivec3 d = glm::abs(png.at(x, y) - want);
            if (d.r < 40 && d.g < 40 && d.b < 40) ++n;
        }
    return n;
}

struct Posed {
    Scene scene;
    Rig rig;
    RigPose pose;
    RigState state;
    std::string pose_path;
};

// The biped's left arm in IK, stretch on, its IK control pulled out past the arm's reach.
Posed stretched_arm() {
    Posed p;
    p.scene = open_scene(bundled_sample("biped"));
    p.rig = build_scene_rig(p.scene).result.rig;
    p.pose = rest_pose(p.rig);
    const int settings = p.rig.find_control("L_armSettings_ctrl");
    p.pose.attributes[size_t(p.rig.find_attribute(settings, "ikFk"))] = 100.0f;
    p.pose.attributes[size_t(p.rig.find_attribute(settings, "stretch"))] = 1.0f;
    p.pose.channels[size_t(p.rig.find_control("L_armIk_ctrl"))].translate = glm::vec3(0.3f, -0.1f, 0.0f) * p.rig.height;
    p.state.resize(p.rig);
    evaluate(p.rig, p.pose, p.state);
    p.pose_path = test::temp_dir() + "/arm.json";
    save_pose(p.rig, p.pose, p.pose_path);
    return p;
}

}  // namespace

TEST(RenderTeach, ExplainDrawsTheIkOverlayWhereTheRigIsAndPrintsItsNumbers) {
    Posed p = stretched_arm();
    const std::string out = test::temp_dir() + "/explain.png";
    const auto r = test::run_rigstudio("render '" + bundled_sample("biped") + "' --pose '" + p.pose_path +
                                       "' --explain L_armIk_ctrl --view front --size 1000x1000 --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Explanation e = explain_control(p.rig, p.pose, p.state, p.rig.find_control("L_armIk_ctrl"));
    ASSERT_EQ(e.two_bone.size(), 1u);
    const TwoBoneIkReadout& ik = e.two_bone[0];
    ASSERT_GT(ik.stretch, 1.05f);
    // The numbers printed are the rig's own (the lines core makes of them).
    EXPECT_NE(r.out.find("Inverse kinematics (IK)"), std::string::npos) << r.out;
    for (const std::string& line : explanation_lines(p.rig, e)) EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;

    const test::PngImage png = test::load_png(out);
    ASSERT_EQ(png.w, kW);
    Camera cam;
    cam.set_view(View::Front);
    cam.frame(p.scene.bounds);
    const auto at = [&](const glm::vec3& w) { return glm::vec2(cam.project(w, kW, kH)); };
    // A and B in the bone colour at the middle of each bone, the joints ringed.
    EXPECT_GT(pixels_of(png, at(glm::mix(ik.root, ik.mid, 0.5f)), 3, kTeachBoneColor), 2);
    EXPECT_GT(pixels_of(png, at(glm::mix(ik.mid, ik.end_position, 0.5f)), 3, kTeachBoneColor), 2);
    EXPECT_GT(pixels_of(png, at(ik.mid), 12, kTeachBoneColor), 10);
    // Stretched: the bones reach the target, and X beyond C is drawn in the stretch colour
    // (under the stretched lower bone, which the line from C to X runs beside).
    const glm::vec3 aim = glm::normalize(ik.target - ik.root);
    const glm::vec3 beyond = ik.root + aim * (0.5f * (ik.c + ik.x));
    EXPECT_GT(pixels_of(png, at(beyond), 4, kTeachStretchColor) + pixels_of(png, at(beyond), 4, kTeachBoneColor), 2);
    EXPECT_GT(pixels_of(png, at(ik.pole), 10, kTeachPoleColor), 6);
    // Nothing of the overlay where the rig is not: the right arm, mirrored.
    const glm::vec3 right_mid(-ik.mid.x, ik.mid.y, ik.mid.z);
    EXPECT_EQ(pixels_of(png, at(right_mid), 12, kTeachBoneColor), 0);
    EXPECT_EQ(pixels_of(png, at(right_mid), 12, kTeachPoleColor), 0);
}

TEST(RenderTeach, TeachOffStretchDrawsTheArmAtRestLength) {
    Posed p = stretched_arm();
    const std::string out = test::temp_dir() + "/explain_off.png";
    const auto r = test::run_rigstudio("render '" + bundled_sample("biped") + "' --pose '" + p.pose_path +
                                       "' --explain L_armIk_ctrl --teach-off stretch --view front --size 1000x1000 --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("stretch 1.000 (no stretch)"), std::string::npos) << r.out;
    TeachSwitches off;
    off.stretch = false;
    const TeachEvaluation teach(p.rig, off);
    evaluate(p.rig, p.pose, p.state, teach.options());
    const TwoBoneIkReadout ik = explain_control(p.rig, p.pose, p.state, p.rig.find_control("L_armIk_ctrl"), teach.options()).two_bone.at(0);
    ASSERT_LT(glm::length(ik.end_position - ik.root), ik.x - 0.02f * p.rig.height);  // short of the target
    const test::PngImage png = test::load_png(out);
    Camera cam;
    cam.set_view(View::Front);
    cam.frame(p.scene.bounds);
    const glm::vec2 wrist(cam.project(ik.end_position, kW, kH));
    EXPECT_GT(pixels_of(png, wrist, 12, kTeachBoneColor), 10);  // the ring on the wrist at rest length
    // The unreached part of X, the stretch colour, between the wrist and the target.
    const glm::vec2 gap(cam.project(glm::mix(ik.root + glm::normalize(ik.target - ik.root) * ik.c, ik.target, 0.5f), kW, kH));
    EXPECT_GT(pixels_of(png, gap, 3, kTeachStretchColor), 1);
}

TEST(RenderTeach, BadControlOrMechanismIsOneLine) {
    const std::string out = test::temp_dir() + "/bad.png";
    auto r = test::run_rigstudio("render '" + bundled_sample("biped") + "' --explain L_tentacle_ctrl --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("no control 'L_tentacle_ctrl'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("biped.glb"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    r = test::run_rigstudio("render '" + bundled_sample("biped") + "' --explain L_armIk_ctrl --teach-off elbows --out '" + out + "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.err.find("'elbows'"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}
