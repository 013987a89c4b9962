// `rigstudio render --heat JOINT`: the joint's skin weights as a heat map. Red (weight 1) on
// the part the joint moves, blue (weight 0) far from it.
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "render/camera.h"
#include "support/png_image.h"
#include "support/test_support.h"

using namespace rs;

TEST(RenderHeat, ThighIsRedAndTheOtherLegBlue) {
    const std::string out = test::temp_dir() + "/heat.png";
    const auto r = test::run_rigstudio("render '" + bundled_sample("biped") +
                                       "' --heat L_hip_jnt --view front --size 800x800 --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const test::PngImage png = test::load_png(out);
    ASSERT_EQ(png.w, 800);
    const Scene scene = open_scene(bundled_sample("biped"));
    const Skeleton skel = build_scene_rig(scene).result.rig.skeleton;
    Camera cam;
    cam.set_view(View::Front);
    cam.frame(scene.bounds);
    // Middle of each thigh, on the front surface: between the hip and the knee joints.
    auto thigh = [&](const char* hip, const char* knee) {
        const glm::vec3 p = glm::mix(skel.joints[skel.find(hip)].position(), skel.joints[skel.find(knee)].position(), 0.5f);
        const glm::vec3 s = cam.project(p, 800, 800);
        return png.at(int(s.x) + 6, int(s.y));  // beside the bone line drawn through the joints
    };
    const glm::ivec3 left = thigh("L_hip_jnt", "L_knee_jnt"), right = thigh("R_hip_jnt", "R_knee_jnt");
    EXPECT_GT(left.r, 150) << left.r << " " << left.g << " " << left.b;
    EXPECT_LT(left.b, 80);
    EXPECT_GT(right.b, 120) << right.r << " " << right.g << " " << right.b;
    EXPECT_LT(right.r, 60);
    const auto bad = test::run_rigstudio("render '" + bundled_sample("biped") + "' --heat L_tail_jnt --out '" + out + "'");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find("no joint 'L_tail_jnt'"), std::string::npos) << bad.err;
}
