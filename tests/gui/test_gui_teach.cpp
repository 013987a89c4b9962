// The teaching view as a student uses it (real X input from xdotool under Xvfb, issue #14): a
// posed character opens, the left foot's IK control is picked, T opens Explain, and the foot is
// dragged up with the translate manipulator. The IK numbers the overlay shows (read through the
// "teach-ik" hook) change during the drag and after it equal the saved pose's own (core
// explain_control); the overlay's colours are on screen near the leg; switching the pole vector
// off moves the knee and leaves the saved project byte for byte; the rig graph (G) lists the
// knee, says what it computes when hovered, and a click on the pole's node selects the pole;
// build playback steps forward and back through the named stages.
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/teach/explain.h"
#include "core/teach/teach_switches.h"
#include "render/camera.h"
#include "render/teach_overlay.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <cmath>
#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 800;

std::optional<std::string> nth_screenshot(test::AppProcess& app, size_t n) {
    const std::string prefix = "rigstudio: screenshot ";
    for (;;) {
        size_t seen = 0;
        for (const std::string& line : app.lines())
            if (line.rfind(prefix, 0) == 0 && ++seen == n) return line.substr(prefix.size());
        if (!app.next_line()) return std::nullopt;
    }
}

// Pixels within `radius` of `at` close to the colour (each channel within 40).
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

}  // namespace

TEST(GuiTeach, ExplainFollowsTheFootDragAndSwitchesNeverReachTheProject) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb"), project_path = dir + "/hero.rig.json";
    {  // a posed character: the left foot forward and up a little, so the knee bends
        Scene scene = open_scene(mesh);
        const Rig rig = build_scene_rig(scene).result.rig;
        RigPose pose = rest_pose(rig);
        pose.channels[size_t(rig.find_control("L_legIk_ctrl"))].translate = glm::vec3(0.0f, 0.04f, 0.05f) * rig.height;
        scene.project.pose = capture_pose(rig, pose);
        save_project(scene.project, project_path);
    }
    test::GuiSession s(project_path, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Built the rig").has_value()) << "the posed project did not open posed";
    ASSERT_TRUE(s.click_hook("picker:L_legIk_ctrl"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: selected L_legIk_ctrl").has_value());
    s.move({kW / 2.0f, 60.0f});
    s.press("t");
    const std::vector<float> before = s.hook("teach-ik");
    ASSERT_EQ(before.size(), 6u) << "Explain shows no IK numbers for the foot";

    // Drag the Y arrow up 80 pixels of an 800-pixel view (the 3D view is shorter above the
    // timeline: the same lift is fewer pixels); halfway the numbers have already moved.
    const float step = 10.0f * float(test::kRigViewHeight) / float(kH);
    s.press("w");
    const std::vector<float> handles = s.hook("manipulator translate");
    ASSERT_EQ(handles.size(), 8u) << "no translate manipulator";
    const glm::vec2 grab(handles[2], handles[3]);
    s.move(grab);
    test::xdotool("mousedown 1");
    s.app.wait_frames();
    for (int i = 1; i <= 4; ++i) s.move(grab - glm::vec2(0.0f, std::round(step * i)));
    const std::vector<float> during = s.hook("teach-ik");
    for (int i = 5; i <= 8; ++i) s.move(grab - glm::vec2(0.0f, std::round(step * i)));
    test::xdotool("mouseup 1");
    s.app.wait_frames();
    const std::vector<float> after = s.hook("teach-ik");
    ASSERT_EQ(during.size(), 6u);
    ASSERT_EQ(after.size(), 6u);
    // The foot came up towards the hip: X shrinks, C (the rest chain) stays, the knee moves.
    EXPECT_LT(during[0], before[0] - 1e-3f);
    EXPECT_LT(after[0], during[0] - 1e-3f);
    EXPECT_EQ(after[1], before[1]);
    EXPECT_EQ(after[2], 1.0f);  // X below C: no stretch
    EXPECT_GT(std::fabs(after[4] - before[4]) + std::fabs(after[5] - before[5]), 1e-3f);

    // The Explain panel (at 318, 28) covers the raised knee in the shorter 3D view: collapsed
    // by its title bar's arrow for the picture, opened again after it.
    const glm::vec2 collapse_arrow(329.0f, 37.0f);
    s.click(collapse_arrow);
    s.move({kW - 40.0f, kH - 60.0f});  // off the handles and the windows for the picture
    s.press("F12");
    const auto shot = nth_screenshot(s.app, 1);
    ASSERT_TRUE(shot.has_value());
    s.click(collapse_arrow);
    s.press("ctrl+s");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + project_path).has_value());
    const std::string saved = test::read_file(project_path);

    // Pole vector off: the knee falls back to the default plane; the project does not change.
    ASSERT_TRUE(s.click_hook("teach:Polevector")) << "no pole vector switch";
    const std::vector<float> pole_off = s.hook("teach-ik");
    ASSERT_EQ(pole_off.size(), 6u) << [&] { std::string t; for (const std::string& l : s.app.lines()) if (l.rfind("frame", 0) != 0) t += l + "\n"; return t; }();
    EXPECT_EQ(pole_off[0], after[0]);
    s.move({kW - 40.0f, kH - 60.0f});
    s.press("ctrl+s");
    s.app.wait_frames(4);
    EXPECT_EQ(test::read_file(project_path), saved) << "a switched-off pole reached the saved project";

    // Build playback, forward and back: each stage named, the later stages' controls hidden.
    ASSERT_TRUE(s.click_hook("teach:Buildplayback"));
    EXPECT_TRUE(s.app.seen_or_wait("hook teach-stage 1 Joints").has_value());
    ASSERT_TRUE(s.click_hook("teach:forward"));
    ASSERT_TRUE(s.click_hook("teach:forward"));
    EXPECT_TRUE(s.app.seen_or_wait("hook teach-stage 3 Neck and head").has_value());
    ASSERT_TRUE(s.click_hook("teach:back"));
    EXPECT_TRUE(s.app.seen_or_wait("hook teach-stage 2 Spine").has_value());
    ASSERT_TRUE(s.click_hook("teach:Buildplayback"));  // off again: every control back

    // The rig graph: the knee is listed and says what computes it; the pole's node selects the pole.
    s.press("g");
    const std::vector<float> knee = s.hook("graph:L_knee_jnt");
    ASSERT_EQ(knee.size(), 2u) << "the graph does not list the knee";
    s.move({knee[0], knee[1]});
    s.app.wait_frames(3);
    bool described = false;
    for (const std::string& line : s.app.lines())
        described = described || line.rfind("hook graph-hover DEF L_knee_jnt: IK/FK blend", 0) == 0;
    EXPECT_TRUE(described) << "hovering the knee does not say it is the IK/FK blend";
    ASSERT_TRUE(s.click_hook("graph:L_legPole_ctrl"));
    EXPECT_TRUE(s.app.seen_or_wait("rigstudio: selected L_legPole_ctrl").has_value());
    ASSERT_TRUE(s.click_hook("button:ExportSVG"));
    EXPECT_TRUE(s.app.seen_or_wait("rigstudio: Saved the rig graph to " + dir + "/hero_rig_graph.svg").has_value());
    EXPECT_NE(test::read_file(dir + "/hero_rig_graph.svg").find(">L_legPole_ctrl</text>"), std::string::npos);
    s.quit();

    // The numbers shown after the drag are the saved pose's own.
    const Scene scene = open_scene(project_path);
    const Rig rig = build_scene_rig(scene).result.rig;
    const RigPose pose = resolve_pose(rig, scene.project.pose, project_path);
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    const int foot = rig.find_control("L_legIk_ctrl");
    const Explanation e = explain_control(rig, pose, state, foot);
    ASSERT_EQ(e.two_bone.size(), 1u);
    EXPECT_NEAR(after[0], e.two_bone[0].x, 2e-5f);
    EXPECT_NEAR(after[1], e.two_bone[0].c, 2e-5f);
    EXPECT_NEAR(after[3], e.two_bone[0].mid.x, 2e-5f);
    EXPECT_NEAR(after[4], e.two_bone[0].mid.y, 2e-5f);
    EXPECT_NEAR(after[5], e.two_bone[0].mid.z, 2e-5f);
    // With the pole off, the knee the app showed is the one the rig gives without it.
    TeachSwitches off;
    off.pole = false;
    const TeachEvaluation teach(rig, off);
    evaluate(rig, pose, state, teach.options());
    const TwoBoneIkReadout r = explain_control(rig, pose, state, foot, teach.options()).two_bone.at(0);
    EXPECT_NEAR(pole_off[3], r.mid.x, 2e-5f);
    EXPECT_NEAR(pole_off[4], r.mid.y, 2e-5f);
    EXPECT_NEAR(pole_off[5], r.mid.z, 2e-5f);

    // The overlay on screen: the bone colour around the knee and the foot, as the app's camera projects them.
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(scene.bounds);
    evaluate(rig, pose, state);
    const TwoBoneIkReadout& ik = e.two_bone[0];
    const test::PngImage png = test::load_png(*shot);
    ASSERT_EQ(png.w, kW);
    for (const glm::vec3& p : {ik.mid, ik.end_position}) {
        const glm::vec2 at(camera.project(p, kW, test::kRigViewHeight));
        EXPECT_GT(pixels_of(png, at, 12, kTeachBoneColor), 8) << "no overlay near " << at.x << ", " << at.y;
    }
    EXPECT_GT(pixels_of(png, glm::vec2(camera.project(ik.pole, kW, test::kRigViewHeight)), 12, kTeachPoleColor), 4) << "no pole mark";
}
