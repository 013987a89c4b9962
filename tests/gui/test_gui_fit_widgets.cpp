// A user fitting widgets: start the app under Xvfb, drag a left widget with the mouse (real
// X events from xdotool), save with Ctrl+S, and check the saved project: the widget moved
// where the cursor went, the widgets below it with it, and its right partner is its exact
// mirror image.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/widgets/widget_groups.h"
#include "render/camera.h"
#include "support/app_process.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <filesystem>
#include <map>
#include <sstream>

using namespace rs;
namespace fs = std::filesystem;

namespace {

std::map<std::string, glm::vec2> read_widget_positions(test::AppProcess& app) {
    std::map<std::string, glm::vec2> out;
    while (auto line = app.next_line()) {
        if (*line == "rigstudio: ready") break;
        std::istringstream in(*line);
        std::string tag, name;
        glm::vec2 p;
        if (in >> tag >> name >> p.x >> p.y && tag == "widget") out[name] = p;
    }
    return out;
}

// A left widget clear of the panel and of every other widget, so a click picks it alone.
std::string pick_target(const std::map<std::string, glm::vec2>& screen, int width, int height) {
    std::string best;
    float best_clearance = 0.0f;
    for (const auto& [name, p] : screen) {
        if (name.rfind("L_", 0) != 0 || p.x < kPanelWidth + 80 || p.x > width - 80 || p.y < 80 || p.y > height - 80) continue;
        float clearance = 1e9f;
        for (const auto& [other, q] : screen)
            if (other != name) clearance = std::min(clearance, glm::length(p - q));
        if (clearance > best_clearance) {
            best_clearance = clearance;
            best = name;
        }
    }
    return best_clearance > 14.0f ? best : "";
}

}  // namespace

TEST(GuiFitWidgets, DragLeftWidgetSaveAndMirror) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("quadruped", dir + "/dog.glb");

    test::AppProcess app({mesh, "--size", "1280x800"}, {"RIGSTUDIO_TEST_HOOKS=1", "XDG_STATE_HOME=" + dir + "/state"});
    const auto screen = read_widget_positions(app);
    ASSERT_FALSE(screen.empty()) << "the app never said it was ready";
    const std::string window = test::xdotool("search --sync --limit 1 --name 'RigStudio'");
    ASSERT_FALSE(window.empty());
    test::xdotool("windowfocus --sync " + window);  // keys go to the focused window (XTEST)

    const std::string target = pick_target(screen, 1280, 800);
    ASSERT_FALSE(target.empty()) << "no left widget clear enough to click";
    const glm::vec2 from = screen.at(target), to = from + glm::vec2(45.0f, -35.0f);
    // Keys are held for a couple of frames, as a person's are (ImGui samples key state per frame).
    auto press = [&](const std::string& keys) {
        test::xdotool("keydown " + keys);
        ASSERT_TRUE(app.wait_frames());
        test::xdotool("keyup " + keys);
        ASSERT_TRUE(app.wait_frames());
    };
    auto move = [&](glm::vec2 p) {
        test::xdotool("mousemove --window " + window + " " + std::to_string(int(p.x)) + " " + std::to_string(int(p.y)));
    };
    move(from);
    ASSERT_TRUE(app.wait_frames());
    test::xdotool("mousedown 1");
    ASSERT_TRUE(app.wait_frames());
    for (int step = 1; step <= 5; ++step) {
        move(from + (to - from) * (step / 5.0f));
        ASSERT_TRUE(app.wait_frames());
    }
    test::xdotool("mouseup 1");
    ASSERT_TRUE(app.wait_frames());

    // Ctrl+S on a new project asks where to save, offering MESH_STEM.rig.json; Enter accepts.
    press("ctrl+s");
    press("Return");
    const auto saved = app.seen_or_wait("rigstudio: Saved ");
    ASSERT_TRUE(saved.has_value()) << "no save reported";
    const std::string project_path = dir + "/dog.rig.json";
    EXPECT_EQ(*saved, "rigstudio: Saved " + project_path);
    test::xdotool("keydown ctrl+q");  // the app quits while the keys are down
    EXPECT_EQ(app.wait_exit(), 0);
    test::xdotool("keyup ctrl+q");

    const Project saved_project = load_project(project_path);
    const Scene original = open_scene(mesh);
    const int i = saved_project.widgets.find(target);
    const int partner = saved_project.widgets.find(saved_project.widgets.widgets[i].def.mirror);
    ASSERT_GE(partner, 0);
    const glm::vec3 p = saved_project.widgets.widgets[i].position;
    const glm::vec3 q = saved_project.widgets.widgets[partner].position;
    // The widget went where the cursor went, at its own depth.
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(original.bounds);
    const glm::vec3 s = camera.project(p, 1280, 800);
    EXPECT_NEAR(s.x, to.x, 1.5f);
    EXPECT_NEAR(s.y, to.y, 1.5f);
    const glm::vec3 before = original.project.widgets.widgets[i].position;
    EXPECT_NEAR(camera.project(before, 1280, 800).z, s.z, 1e-4f);
    EXPECT_GT(glm::length(p - before), 0.01f * original.bounds.size().y);
    // The partner is the exact mirror image.
    EXPECT_EQ(q, glm::vec3(-p.x, p.y, p.z));
    // The widgets below it came along by the same motion (Children follow, issue #17), their
    // partners mirrored; nothing else moved.
    const WidgetSet& after = saved_project.widgets;
    std::vector<bool> moved(after.size(), false);
    for (int k : widget_subtree(original.project.widgets, i)) {
        moved[k] = true;
        const int kp = after.mirror_of(k);
        if (kp >= 0) moved[kp] = true;
        if (k == i) continue;
        EXPECT_LT(glm::length(after.widgets[k].position - (original.project.widgets.widgets[k].position + (p - before))), 1e-5f)
            << after.widgets[k].def.name;
        if (kp >= 0) {
            EXPECT_EQ(after.widgets[kp].position, mirror_point(after.widgets[k].position));
        }
    }
    for (size_t k = 0; k < after.size(); ++k)
        if (!moved[k] && int(k) != partner) {
            EXPECT_EQ(after.widgets[k].position, original.project.widgets.widgets[k].position) << after.widgets[k].def.name;
        }
}

// Build Rig from the keyboard, back to the widgets with Tab, rebuild with the button.
TEST(GuiBuildRig, KeyAndButtonBuildTheRig) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::AppProcess app({bundled_sample("biped"), "--size", "1280x800"}, {"RIGSTUDIO_TEST_HOOKS=1", "XDG_STATE_HOME=" + dir + "/state"});
    ASSERT_TRUE(app.wait_for("rigstudio: ready").has_value());
    const std::string window = test::xdotool("search --sync --limit 1 --name 'RigStudio'");
    test::xdotool("windowfocus --sync " + window);
    auto press = [&](const std::string& keys) {
        test::xdotool("keydown " + keys);
        ASSERT_TRUE(app.wait_frames());
        test::xdotool("keyup " + keys);
        ASSERT_TRUE(app.wait_frames());
    };
    press("b");
    const auto built = app.seen_or_wait("rigstudio: Built the rig: ");
    ASSERT_TRUE(built.has_value());
    EXPECT_NE(built->find("74 joints"), std::string::npos) << *built;
    press("Tab");
    EXPECT_TRUE(app.seen_or_wait("rigstudio: Editing widgets").has_value());
    // The panel's button sits at the top of the left panel.
    test::xdotool("mousemove --window " + window + " 150 55");
    ASSERT_TRUE(app.wait_frames());
    test::xdotool("mousedown 1");
    ASSERT_TRUE(app.wait_frames());
    test::xdotool("mouseup 1");
    ASSERT_TRUE(app.wait_frames());
    int builds = 0;
    for (const std::string& line : app.lines()) builds += line.rfind("rigstudio: Built the rig: ", 0) == 0;
    EXPECT_EQ(builds, 2) << "the Build Rig button did not rebuild";
    test::xdotool("keydown ctrl+q");
    EXPECT_EQ(app.wait_exit(), 0);
    test::xdotool("keyup ctrl+q");
}

// Skin weights are computed off the UI thread: the window keeps drawing frames until they
// are ready, then the status bar says how each piece was weighted.
TEST(GuiBuildRig, WeightsComputeWhileTheWindowKeepsDrawing) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    test::AppProcess app({bundled_sample("quadruped"), "--size", "1280x800"}, {"RIGSTUDIO_TEST_HOOKS=1", "XDG_STATE_HOME=" + dir + "/state"});
    ASSERT_TRUE(app.wait_for("rigstudio: ready").has_value());
    const std::string window = test::xdotool("search --sync --limit 1 --name 'RigStudio'");
    test::xdotool("windowfocus --sync " + window);
    test::xdotool("keydown b");
    ASSERT_TRUE(app.wait_frames());
    test::xdotool("keyup b");
    const auto ready = app.seen_or_wait("rigstudio: Skin weights ready: ", 120.0);
    ASSERT_TRUE(ready.has_value());
    EXPECT_NE(ready->find("18346 vertices"), std::string::npos) << *ready;
    EXPECT_NE(ready->find("heat"), std::string::npos) << *ready;
    int frames_between = 0;
    bool counting = false;
    for (const std::string& line : app.lines()) {
        if (line.rfind("rigstudio: Built the rig", 0) == 0) counting = true;
        if (line.rfind("rigstudio: Skin weights ready", 0) == 0) break;
        if (counting && line.rfind("frame ", 0) == 0) ++frames_between;
    }
    EXPECT_GE(frames_between, 2) << "the window stopped drawing while the weights were computed";
    test::xdotool("keydown ctrl+q");
    EXPECT_EQ(app.wait_exit(), 0);
    test::xdotool("keyup ctrl+q");
}
