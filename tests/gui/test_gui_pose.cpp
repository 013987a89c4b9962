// A user posing (real X input from xdotool under Xvfb): build the rig, pick the left foot's
// IK control in the picker, drag it up with the translate manipulator, set foot roll in the
// channel box, save; the saved pose and the joints it gives are checked. A click on a control
// curve in the viewport selects it, the arrow keys pick-walk, and a click on empty space
// clears the selection.
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "render/camera.h"
#include "render/rig_drawing.h"
#include "support/gui_session.h"
#include "support/test_support.h"

#include <stb_image.h>

#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 800;

glm::vec3 joint(const Rig& rig, const RigState& s, const char* name) { return glm::vec3(joint_world(rig, s, rig.skeleton.find(name))[3]); }

}  // namespace

TEST(GuiPose, PickDragFootRollAndSave) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";

    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Built the rig").has_value());
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value());
    // The picker's button for the left foot's IK control.
    const std::vector<float> button = s.hook("picker:L_legIk_ctrl");
    ASSERT_EQ(button.size(), 2u) << "the picker did not show the control";
    s.click({button[0], button[1]});
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: selected L_legIk_ctrl").has_value());

    // W: the translate manipulator; drag its Y arrow up by 90 pixels.
    s.move({kW / 2.0f, 60.0f});
    s.press("w");
    const std::vector<float> handles = s.hook("manipulator translate");
    ASSERT_EQ(handles.size(), 8u) << "no translate manipulator";
    s.drag({handles[2], handles[3]}, {handles[2], handles[3] - 90.0f}, 9);

    // Foot roll in the channel box: Ctrl+click the slider to type a value.
    const std::vector<float> roll = s.hook("field:footRoll");
    ASSERT_EQ(roll.size(), 2u);
    s.click({roll[0], roll[1]}, "ctrl");
    test::xdotool("type --delay 50 30");
    s.app.wait_frames();
    s.press("Return");

    // Into the pose library, with a thumbnail.
    const std::vector<float> save_pose = s.hook("button:SavePose");
    ASSERT_EQ(save_pose.size(), 2u);
    s.click({save_pose[0], save_pose[1]});
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved pose 'pose' to the library").has_value());

    s.move({kW / 2.0f, 60.0f});
    s.press("ctrl+s");  // a new project: Save As offers MESH_STEM.rig.json; Enter accepts
    s.press("Return");
    // The project's own line: "Saved " alone would match the pose line above and not wait.
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + dir + "/hero.rig.json").has_value());
    s.quit();

    // The saved pose: the foot went straight up along its Y, with 30 degrees of roll.
    const Project project = load_project(dir + "/hero.rig.json");
    ASSERT_EQ(project.pose.controls.count("L_legIk_ctrl"), 1u);
    const NamedControlPose& foot = project.pose.controls.at("L_legIk_ctrl");
    EXPECT_EQ(foot.attributes.at("footRoll"), 30.0f);
    EXPECT_EQ(project.pose.controls.size(), 1u);
    ASSERT_EQ(project.library.size(), 1u);
    EXPECT_EQ(project.library[0].pose.controls.at("L_legIk_ctrl").attributes.at("footRoll"), 30.0f);
    int tw = 0, th = 0, channels = 0;
    const auto* png = reinterpret_cast<const unsigned char*>(project.library[0].thumbnail_png.data());
    ASSERT_TRUE(stbi_info_from_memory(png, int(project.library[0].thumbnail_png.size()), &tw, &th, &channels));
    EXPECT_EQ(tw, 128);
    EXPECT_EQ(th, 128);
    const Scene scene = open_scene(dir + "/hero.rig.json");
    const Rig rig = build_scene_rig(scene).result.rig;
    EXPECT_GT(foot.translate.y, 0.03f * rig.height);
    EXPECT_LT(std::fabs(foot.translate.x) + std::fabs(foot.translate.z), 1e-3f * foot.translate.y);
    // 90 pixels at the foot's depth in the app's default camera.
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(scene.bounds);
    RigState rest, posed;
    rest.resize(rig);
    posed.resize(rig);
    evaluate(rig, rest_pose(rig), rest);
    evaluate(rig, resolve_pose(rig, project.pose, "saved"), posed);
    const glm::vec3 ball_rest = joint(rig, rest, "L_ball_jnt");
    const float up = 90.0f * camera.pixel_size_at(glm::vec3(rest.world[rig.controls[rig.find_control("L_legIk_ctrl")].node][3]), test::kRigViewHeight);
    EXPECT_NEAR(foot.translate.y, up, 0.1f * up);
    // Rolling onto the ball lifts the heel about the ball: the ball rose with the control,
    // the ankle rose more; the right leg stayed.
    const glm::vec3 ball = joint(rig, posed, "L_ball_jnt");
    EXPECT_NEAR(ball.y - ball_rest.y, foot.translate.y, 2e-3f * rig.height);
    EXPECT_GT(joint(rig, posed, "L_ankle_jnt").y - joint(rig, rest, "L_ankle_jnt").y, foot.translate.y + 0.01f * rig.height);
    EXPECT_LT(glm::length(joint(rig, posed, "R_ankle_jnt") - joint(rig, rest, "R_ankle_jnt")), 1e-6f);
}

TEST(GuiPose, ClickingACurveInTheViewportSelectsIt) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::GuiSession s(bundled_sample("biped"), dir);
    ASSERT_TRUE(s.start());
    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Built the rig").has_value());
    // Where the app draws the left hand's IK box: its rest curve in the app's default camera.
    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    RigState rest;
    rest.resize(rig);
    evaluate(rig, rest_pose(rig), rest);
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(scene.bounds);
    const RigControl& hand = rig.controls[rig.find_control("L_armIk_ctrl")];
    std::vector<glm::vec3> segments;
    control_curve_segments(hand, rest.world[hand.node], segments);
    const glm::vec2 at(camera.project(glm::mix(segments[0], segments[1], 0.5f), kW, test::kRigViewHeight));
    s.click(at);
    EXPECT_TRUE(s.app.seen_or_wait("rigstudio: selected L_armIk_ctrl").has_value());
    // The arrow keys pick-walk: Right to the mirror side, Down and Up along the chain.
    s.press("Right");
    EXPECT_TRUE(s.app.seen_or_wait("rigstudio: selected R_armIk_ctrl").has_value());
    s.press("Up");
    const std::string up = "rigstudio: selected " + rig.controls[rig.controls[rig.find_control("R_armIk_ctrl")].pick_parent].name;
    EXPECT_TRUE(s.app.seen_or_wait(up).has_value()) << up;
    s.click({kW - 320.0f, kH - 160.0f});  // empty space near the bottom right of the viewport, above the timeline
    EXPECT_TRUE(s.app.seen_or_wait("rigstudio: selection cleared").has_value());
    s.quit();
}
