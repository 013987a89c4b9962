// The first ten minutes (issue #17), as a user does them with real X input from xdotool:
// - rig mode: in the front view, clicking the arm's IK box in the picker switches the arm to
//   IK, matched (items 3); the translate manipulator's centre square dragged 120 px down moves
//   it 120 px' worth straight down, not along Z (item 1); foot roll dragged 58 px over its
//   field and nudged one wheel notch is 34.8 + 5 degrees (item 4);
// - widget mode: dragging the elbow carries the wrist and the 20 fingers, Shift+click adds the
//   knee and a drag moves both groups, Delete removes the knee and what hangs below it on both
//   sides (item 2).
// The saved project is read back and checked, number by number.
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/widgets/widget_groups.h"
#include "render/camera.h"
#include "support/gui_session.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <algorithm>
#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 800;

void save_new_project(test::GuiSession& s, const std::string& path) {
    s.move({kW / 2.0f, 40.0f});
    s.press("ctrl+s");  // a new project: Save As offers MESH_STEM.rig.json; Enter accepts
    s.press("Return");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + path).has_value());
}

Camera front_camera(const Scene& scene) {
    Camera c;
    c.set_view(View::Front);
    c.frame(scene.bounds);
    return c;
}

glm::vec3 control_at(const Rig& rig, const RigState& s, const char* name) {
    return glm::vec3(s.world[rig.controls[rig.find_control(name)].node][3]);
}

// The screen clearance of a widget from every other one (so a click picks it alone).
float clearance(const WidgetSet& set, const Camera& camera, int i) {
    float best = 1e9f;
    const glm::vec2 p(camera.project(set.widgets[i].position, kW, kH));
    for (size_t k = 0; k < set.size(); ++k)
        if (int(k) != i) best = std::min(best, glm::length(glm::vec2(camera.project(set.widgets[k].position, kW, kH)) - p));
    return best;
}

}  // namespace

TEST(GuiEditing, IkGrabCentreSquareDragAndFineSliders) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Built the rig").has_value());
    s.move({kW / 2.0f, 40.0f});
    s.press("1");  // the front view

    // The arm starts in FK: its IK box in the picker is the inactive side; clicking it switches.
    ASSERT_TRUE(s.click_hook("picker:L_armIk_ctrl"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: selected L_armIk_ctrl").has_value());
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: L_arm switched to IK (matched): L_armIk_ctrl was inactive").has_value());

    // W, then the centre square dragged straight down 120 px.
    s.move({kW / 2.0f, 40.0f});
    s.press("w");
    const std::vector<float> handles = s.hook("manipulator translate");
    ASSERT_EQ(handles.size(), 8u) << "no translate manipulator";
    const glm::vec2 centre(std::round(handles[6]), std::round(handles[7]));
    s.drag(centre, centre + glm::vec2(0.0f, 120.0f), 12);

    // Foot roll: 58 px to the right over its field, then one wheel notch up over it.
    ASSERT_TRUE(s.click_hook("picker:L_legIk_ctrl"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: selected L_legIk_ctrl").has_value());
    const std::vector<float> roll = s.hook("field:footRoll");
    ASSERT_EQ(roll.size(), 2u);
    const glm::vec2 field(std::round(roll[0]), std::round(roll[1]));
    s.drag(field, field + glm::vec2(58.0f, 0.0f), 10);
    s.move(field);
    test::xdotool("click 4");  // the wheel, one notch up
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: footRoll = ").has_value());

    save_new_project(s, dir + "/hero.rig.json");
    s.quit();

    const Project project = load_project(dir + "/hero.rig.json");
    const Scene scene = open_scene(dir + "/hero.rig.json");
    const Rig rig = build_scene_rig(scene).result.rig;
    ASSERT_EQ(project.pose.controls.count("L_armSettings_ctrl"), 1u);
    EXPECT_EQ(project.pose.controls.at("L_armSettings_ctrl").attributes.at("ikFk"), 100.0f);  // now IK
    // The arm's IK control went 120 px' worth straight down in the front view (in rig mode the
    // 3D view ends above the timeline: test::kRigViewHeight): no Z at all.
    NamedPose switched_only = project.pose;
    switched_only.controls.erase("L_armIk_ctrl");
    RigState rest, posed;
    rest.resize(rig);
    posed.resize(rig);
    evaluate(rig, resolve_pose(rig, switched_only, "switched"), rest);
    evaluate(rig, resolve_pose(rig, project.pose, "saved"), posed);
    const glm::vec3 start = control_at(rig, rest, "L_armIk_ctrl");
    const glm::vec3 moved = control_at(rig, posed, "L_armIk_ctrl") - start;
    const float down = 120.0f * front_camera(scene).pixel_size_at(start, test::kRigViewHeight);
    EXPECT_NEAR(-moved.y, down, 0.01f * down);
    EXPECT_LT(std::fabs(moved.z), 1e-4f * down);
    EXPECT_LT(std::fabs(moved.x), 0.01f * down);
    // 58 px at a quarter of 360 degrees per 150 px field, plus a 5 degree notch.
    EXPECT_NEAR(project.pose.controls.at("L_legIk_ctrl").attributes.at("footRoll"), 58.0f * 0.6f + 5.0f, 0.11f);
}

TEST(GuiEditing, ChildrenFollowGroupMoveAndDeleteAPart) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    const Scene original = open_scene(mesh);
    const WidgetSet& set0 = original.project.widgets;
    const Camera camera = front_camera(original);
    const int elbow = set0.find("L_elbow_wdg"), knee = set0.find("L_knee_wdg");
    ASSERT_GT(clearance(set0, camera, elbow), 12.0f);
    ASSERT_GT(clearance(set0, camera, knee), 12.0f);
    auto screen = [&](const glm::vec3& p) { return glm::round(glm::vec2(camera.project(p, kW, kH))); };
    const float px = camera.pixel_size_at(set0.widgets[elbow].position, kH);  // orthographic: one size
    const glm::vec3 d1(30.0f * px, -20.0f * px, 0.0f), d2(0.0f, 25.0f * px, 0.0f);

    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    s.move({kW / 2.0f, 40.0f});
    s.press("1");
    // The elbow dragged 30 px right and 20 px down: the wrist and its fingers come along.
    const glm::vec2 e0 = screen(set0.widgets[elbow].position);
    s.drag(e0, e0 + glm::vec2(30.0f, 20.0f), 10);
    // Shift+click adds the knee; dragging the knee 25 px up moves both groups.
    const glm::vec2 k0 = screen(set0.widgets[knee].position);
    s.click(k0, "shift");
    s.drag(k0, k0 + glm::vec2(0.0f, -25.0f), 10);
    // A plain click on the right ankle (up 25 px with the left knee's group, mirrored), Delete:
    // it and what hangs below it go, on both sides.
    const int r_ankle = set0.find("R_ankle_wdg");
    ASSERT_GT(clearance(set0, camera, r_ankle), 10.0f);
    s.click(screen(set0.widgets[r_ankle].position + d2));
    s.press("Delete");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Removed 12 widgets").has_value());
    save_new_project(s, dir + "/hero.rig.json");
    s.quit();

    const Project saved = load_project(dir + "/hero.rig.json");
    const WidgetSet& set = saved.widgets;
    const std::vector<int> arm = widget_subtree(set0, elbow);
    EXPECT_EQ(arm.size(), 22u);  // elbow, wrist, 20 fingers
    std::vector<bool> checked(set0.size(), false);
    for (int i : arm) {
        const std::string& name = set0.widgets[i].def.name;
        const int j = set.find(name);
        ASSERT_GE(j, 0) << name;
        EXPECT_LT(glm::length(set.widgets[j].position - (set0.widgets[i].position + d1 + d2)), 1.5f * px) << name;
        const int mj = set.find(set0.widgets[i].def.mirror);
        ASSERT_GE(mj, 0);
        EXPECT_EQ(set.widgets[mj].position, mirror_point(set.widgets[j].position)) << name;
        checked[i] = checked[set0.find(set0.widgets[i].def.mirror)] = true;
    }
    // The knee (its lower leg was removed with the ankle) moved by the second drag only.
    const int kj = set.find("L_knee_wdg");
    ASSERT_GE(kj, 0);
    EXPECT_LT(glm::length(set.widgets[kj].position - (set0.widgets[knee].position + d2)), 1.5f * px);
    checked[knee] = checked[set0.find("R_knee_wdg")] = true;
    // The ankles and everything below them are gone on both sides; everything else stayed.
    for (const char* gone : {"L_ankle_wdg", "R_ankle_wdg", "L_ball_wdg", "R_toe_wdg", "L_heel_wdg", "R_bankOut_wdg"})
        EXPECT_EQ(set.find(gone), -1) << gone;
    EXPECT_EQ(set.size(), set0.size() - 12);
    for (size_t i = 0; i < set0.size(); ++i) {
        const int j = set.find(set0.widgets[i].def.name);
        if (checked[i] || j < 0) continue;
        EXPECT_EQ(set.widgets[j].position, set0.widgets[i].position) << set0.widgets[i].def.name << " moved";
    }
}

// Item 7: Esc closes an open menu; a 100 px right drag orbits 30 degrees (it was 46); quitting
// with unsaved changes asks, Esc cancels (the app keeps running), and Quit without saving quits.
TEST(GuiEditing, EscapeClosesMenusOrbitIsSaneAndQuitAsks) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::GuiSession s(bundled_sample("quadruped"), dir);
    ASSERT_TRUE(s.start());
    ASSERT_TRUE(s.click_hook("menu:File"));
    ASSERT_EQ(s.hook("popups"), std::vector<float>{1.0f});
    s.press("Escape");
    EXPECT_EQ(s.hook("popups"), std::vector<float>{0.0f});

    const std::vector<float> before = s.hook("camera");
    ASSERT_EQ(before.size(), 2u);
    const glm::vec2 from(kW - 400.0f, kH - 150.0f);  // empty viewport, clear of the panels
    s.move(from);
    test::xdotool("mousedown 3");
    s.app.wait_frames();
    for (int i = 1; i <= 10; ++i) s.move(from + glm::vec2(10.0f * i, 0.0f));
    test::xdotool("mouseup 3");
    const std::vector<float> after = s.hook("camera");
    ASSERT_EQ(after.size(), 2u);
    EXPECT_NEAR(before[0] - after[0], 30.0f, 0.05f);  // dragging right turns the view left
    EXPECT_NEAR(after[1], before[1], 0.01f);

    s.press("m");  // mirror now: an unsaved change
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Mirrored left to right").has_value());
    s.press("ctrl+q");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Unsaved changes").has_value());
    ASSERT_TRUE(s.app.wait_frames());  // still running, asking
    EXPECT_EQ(s.hook("popups"), std::vector<float>{1.0f});
    s.press("Escape");  // Cancel
    EXPECT_EQ(s.hook("popups"), std::vector<float>{0.0f});
    ASSERT_TRUE(s.app.wait_frames());
    s.press("ctrl+q");
    EXPECT_EQ(s.hook("popups"), std::vector<float>{1.0f});
    const std::vector<float> quit = s.hook("button:QuitWithoutSaving");
    ASSERT_EQ(quit.size(), 2u);
    s.move({quit[0], quit[1]});
    test::xdotool("mousedown 1");
    s.app.wait_frames(1, 3.0);
    test::xdotool("mouseup 1");
    EXPECT_EQ(s.app.wait_exit(), 0);
}

// Item 5: in the side view, where a hind paw's bank pivots sit on its spot (as on the issue's
// horse), a click selects the paw, and clicks again on the spot go through the pivots and back.
TEST(GuiEditing, JointsBeforePivotsAndClicksCycle) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("quadruped", dir + "/dog.glb");
    Scene scene = open_scene(mesh);
    WidgetSet& set = scene.project.widgets;
    const int paw = set.find("L_hindPaw_wdg"), in = set.find("L_hindBankIn_wdg"), out = set.find("L_hindBankOut_wdg");
    set.move(out, set.widgets[paw].position + glm::vec3(0.03f, 0.0f, 0.0f));  // nearer the side camera
    set.move(in, set.widgets[paw].position - glm::vec3(0.03f, 0.0f, 0.0f));
    const std::string project = dir + "/dog.rig.json";
    save_project(scene.project, project);

    test::GuiSession s(project, dir);
    ASSERT_TRUE(s.start());
    s.move({kW / 2.0f, 40.0f});
    s.press("3");  // the side view
    Camera camera;
    camera.set_view(View::Side);
    camera.frame(scene.bounds);
    const glm::vec2 at = glm::round(glm::vec2(camera.project(set.widgets[paw].position, kW, kH)));
    std::vector<float> picked;
    for (int click = 0; click < 10; ++click) {
        s.click(at);
        const std::vector<float> sel = s.hook("widgets-selected");
        ASSERT_EQ(sel.size(), 1u) << "click " << click;
        picked.push_back(sel[0]);
    }
    EXPECT_EQ(picked[0], float(paw));  // the joint first, though the outer bank is nearer the eye
    // Then every widget on the spot once (the pivots, the right paw behind), back to the paw.
    const auto again = std::find(picked.begin() + 1, picked.end(), float(paw));
    ASSERT_NE(again, picked.end()) << "the clicks never came back to the paw";
    std::vector<float> cycle(picked.begin(), again);
    EXPECT_NE(std::find(cycle.begin(), cycle.end(), float(out)), cycle.end());
    EXPECT_NE(std::find(cycle.begin(), cycle.end(), float(in)), cycle.end());
    std::sort(cycle.begin(), cycle.end());
    EXPECT_EQ(std::adjacent_find(cycle.begin(), cycle.end()), cycle.end()) << "a widget came twice in one cycle";
    s.quit();
}

// Item 6: the pose-name field selects its text on a click, so typing replaces "pose"; with
// "Saved poses as animations" ticked the export window's Export button stays on screen.
TEST(GuiEditing, PoseNameSelectsAllAndExportStaysOnScreen) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value());
    for (const char* name : {"walk", "run"}) {
        ASSERT_TRUE(s.click_hook("field:PoseName"));
        test::xdotool(std::string("type --delay 60 ") + name);
        s.app.wait_frames();
        ASSERT_TRUE(s.click_hook("button:SavePose"));
        ASSERT_TRUE(s.app.seen_or_wait(std::string("rigstudio: Saved pose '") + name + "' to the library").has_value()) << name;
    }
    ASSERT_TRUE(s.click_hook("menu:File"));
    ASSERT_TRUE(s.click_hook("menu:ExportglTF"));
    ASSERT_TRUE(s.click_hook("check:PosesAsAnimations"));
    const std::vector<float> button = s.hook("button:Export");
    ASSERT_EQ(button.size(), 2u);
    EXPECT_LT(button[1], kH - 26.0f);  // above the status bar, inside the window
    EXPECT_GT(button[1], 0.0f);
    ASSERT_TRUE(s.click_hook("button:Export"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: exported " + dir + "/hero_rigged.glb").has_value());
    s.quit();
    EXPECT_TRUE(fs::exists(dir + "/hero_rigged.glb"));
}

// R turns the selection about its parent: in the front view the elbow (with its wrist and
// fingers) turned a quarter turn counter-clockwise about the shoulder by the cursor; S then
// scales the chain from the shoulder by the cursor's distance; Esc puts a third edit back.
TEST(GuiEditing, RotateAboutTheParentAndScaleAChain) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    const Scene original = open_scene(mesh);
    const WidgetSet& set0 = original.project.widgets;
    const Camera camera = front_camera(original);
    const int elbow = set0.find("L_elbow_wdg"), shoulder = set0.find("L_shoulder_wdg");
    const glm::vec2 e0 = glm::round(glm::vec2(camera.project(set0.widgets[elbow].position, kW, kH)));
    const glm::vec2 c = glm::vec2(camera.project(set0.widgets[shoulder].position, kW, kH));

    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    s.move({kW / 2.0f, 40.0f});
    s.press("1");
    s.click(e0);
    // The cursor 120 px from the shoulder, at the elbow's angle; R; then a quarter turn round.
    const glm::vec2 dir0 = glm::normalize(e0 - c);
    const float a0 = std::atan2(-dir0.y, dir0.x);
    auto on_circle = [&](float a, float r) { return glm::round(c + r * glm::vec2(std::cos(a), -std::sin(a))); };
    s.move(on_circle(a0, 120.0f));
    s.press("r");
    for (int i = 1; i <= 9; ++i) s.move(on_circle(a0 + glm::radians(10.0f * i), 120.0f));
    s.click(on_circle(a0 + glm::radians(90.0f), 120.0f));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Turned 22 widgets by ").has_value());
    // S from 120 px to 180 px away: 1.5 times as long.
    s.press("s");
    for (int i = 1; i <= 6; ++i) s.move(on_circle(a0 + glm::radians(90.0f), 120.0f + 10.0f * i));
    s.press("Return");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Scaled 22 widgets by ").has_value());
    // A third, put back with Esc.
    s.press("r");
    s.move(on_circle(a0 + glm::radians(150.0f), 180.0f));
    s.press("Escape");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Put back").has_value());
    save_new_project(s, dir + "/hero.rig.json");
    s.quit();

    const WidgetSet set = load_project(dir + "/hero.rig.json").widgets;
    const glm::vec3 pivot = set0.widgets[shoulder].position;
    EXPECT_EQ(set.widgets[set.find("L_shoulder_wdg")].position, pivot);
    const float scale = 180.0f / 120.0f;
    for (int i : widget_subtree(set0, elbow)) {
        const glm::vec3 was = set0.widgets[i].position - pivot;
        const glm::vec3 expected = pivot + scale * glm::vec3(-was.y, was.x, was.z);  // +90 about +Z, then x1.5
        const int j = set.find(set0.widgets[i].def.name);
        // Pixel-rounded cursor positions: about 0.5 degree and 1% at most.
        EXPECT_LT(glm::length(set.widgets[j].position - expected), 0.015f * scale * glm::length(was) + 1e-4f) << set0.widgets[i].def.name;
        EXPECT_EQ(set.widgets[set.find(set0.widgets[i].def.mirror)].position, mirror_point(set.widgets[j].position));
    }
}
