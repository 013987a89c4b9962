// A user refitting: start the app on the bundled quadruped under Xvfb, drag two left widgets with
// the mouse (xdotool), unlock the second in the panel, save, press Ctrl+F (Auto-fit), save
// again, and read both projects: the widget still locked kept its position bit for bit, the
// unlocked one and everything not hanging from the kept one are back at the fitted positions.
// Screenshots (F12) show the amber rings on the low-confidence widgets, and none once the
// panel's checkbox hides them.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "render/camera.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"
#include "ui/panels.h"

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

using namespace rs;
namespace fs = std::filesystem;

namespace {

std::map<std::string, glm::vec2> widget_screen_positions(const test::AppProcess& app) {
    std::map<std::string, glm::vec2> out;
    for (const std::string& line : app.lines()) {
        std::istringstream in(line);
        std::string tag, name;
        glm::vec2 p;
        if (in >> tag >> name >> p.x >> p.y && tag == "widget") out[name] = p;
    }
    return out;
}

// Left widgets in the view, farthest from any other widget on screen first (a click picks one alone).
std::vector<std::string> clear_left_widgets(const std::map<std::string, glm::vec2>& screen) {
    std::vector<std::pair<float, std::string>> scored;
    for (const auto& [name, p] : screen) {
        if (name.rfind("L_", 0) != 0 || p.x < kPanelWidth + 80 || p.x > 1200 || p.y < 80 || p.y > 720) continue;
        float clearance = 1e9f;
        for (const auto& [other, q] : screen)
            if (other != name) clearance = std::min(clearance, glm::length(p - q));
        if (clearance > 14.0f) scored.push_back({-clearance, name});
    }
    std::sort(scored.begin(), scored.end());
    std::vector<std::string> names;
    for (const auto& s : scored) names.push_back(s.second);
    return names;
}

// The widgets whose fit can read `name`'s position: its module (both sides) and all below it.
std::set<std::string> depending_on(const WidgetSet& set, const std::string& name) {
    const Widget& w = set.widgets[set.find(name)];
    const std::string other = set.widgets[set.mirror_of(set.find(name))].def.module;
    std::set<std::string> out;
    for (const Widget& x : set.widgets) {
        bool below = false;
        for (int p = set.find(x.def.parent); p >= 0 && !below; p = set.find(set.widgets[p].def.parent))
            below = set.widgets[p].def.name == name || set.widgets[p].def.name == w.def.mirror;
        if (below || x.def.module == w.def.module || x.def.module == other) out.insert(x.def.name);
    }
    return out;
}

bool amber(glm::ivec3 c) { return c.r > 220 && c.g > 120 && c.g < 185 && c.b < 60; }

int amber_in_viewport(const std::string& png_path) {
    const test::PngImage img = test::load_png(png_path);
    EXPECT_EQ(img.w, 1280) << png_path;
    int n = 0;
    for (int y = 30; y < img.h - 30; ++y)
        for (int x = int(kPanelWidth) + 4; x < img.w; ++x) n += amber(img.at(x, y));
    return n;
}

}  // namespace

TEST(GuiAutoFit, DraggedWidgetStaysUnlockedOneRefitsAndRingsAreDrawn) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("quadruped", dir + "/dog.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    const auto screen = widget_screen_positions(s.app);
    const Scene fitted = open_scene(mesh);
    const std::vector<std::string> clear = clear_left_widgets(screen);
    ASSERT_GE(clear.size(), 2u) << "no two left widgets clear enough to click";
    const std::string kept = clear[0];
    std::string freed;  // a second one, not hanging from the first
    const std::set<std::string> kept_depends = depending_on(fitted.project.widgets, kept);
    for (size_t i = 1; i < clear.size() && freed.empty(); ++i)
        if (!kept_depends.count(clear[i])) freed = clear[i];
    ASSERT_FALSE(freed.empty());

    auto drag = [&](const std::string& name, glm::vec2 by) {
        const glm::vec2 from = screen.at(name);
        s.drag(from, from + by, 4);
    };
    // Each widget moves alone (Children follow unticked): a group drag would lock the widgets
    // below it as well (DocumentFit.GroupMovesLockEveryMovedWidget).
    ASSERT_TRUE(s.click_hook("checkbox:ChildrenFollow"));
    drag(kept, {40.0f, -30.0f});
    drag(freed, {-30.0f, 25.0f});  // selected by the drag: the panel unlocks it
    ASSERT_TRUE(s.click_hook("button:LockSelected"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Unlocked " + freed).has_value()) << [&] {
        std::string all;
        for (const auto& l : s.app.lines()) if (l.rfind("frame", 0) && l.rfind("widget", 0)) all += l + "\n";
        return all;
    }();
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 1).has_value());
    const std::string project = dir + "/dog.rig.json";
    fs::copy_file(project, dir + "/before.rig.json");

    s.press("ctrl+f");
    const auto fit = s.app.seen_or_wait("rigstudio: Auto-fit: ");
    ASSERT_TRUE(fit.has_value());
    EXPECT_NE(fit->find(" kept (locked)"), std::string::npos) << *fit;
    EXPECT_NE(fit->find(", 2 kept"), std::string::npos) << *fit;  // the kept widget and its partner
    s.press("F12");
    const auto shot = s.app.nth_line("rigstudio: screenshot ", 1);
    ASSERT_TRUE(shot.has_value());
    ASSERT_TRUE(s.click_hook("checkbox:Rings"));
    s.press("F12");
    const auto shot_off = s.app.nth_line("rigstudio: screenshot ", 2);
    ASSERT_TRUE(shot_off.has_value());
    s.press("ctrl+s");
    ASSERT_TRUE(s.app.nth_line("rigstudio: Saved ", 2).has_value());
    s.quit();

    const Project before = load_project(dir + "/before.rig.json"), after = load_project(project);
    const WidgetSet& f = fitted.project.widgets;
    auto at = [](const Project& p, const std::string& n) { return p.widgets.widgets[p.widgets.find(n)]; };
    // The kept widget: locked, moved by the drag, and bit-identical after Auto-fit (its partner too).
    const std::string kept_partner = at(before, kept).def.mirror;
    EXPECT_TRUE(at(before, kept).locked && at(after, kept).locked);
    EXPECT_GT(glm::length(at(before, kept).position - f.widgets[f.find(kept)].position), 0.01f * fitted.bounds.size().y);
    EXPECT_EQ(at(after, kept).position, at(before, kept).position);
    EXPECT_EQ(at(after, kept_partner).position, at(before, kept_partner).position);
    // The unlocked one was away from the fit before and is back on it after.
    EXPECT_FALSE(at(before, freed).locked);
    EXPECT_GT(glm::length(at(before, freed).position - f.widgets[f.find(freed)].position), 0.01f * fitted.bounds.size().y);
    EXPECT_EQ(at(after, freed).position, f.widgets[f.find(freed)].position);
    // Everything the kept widget does not feed is at the fitted position.
    int compared = 0;
    for (const Widget& w : f.widgets) {
        if (kept_depends.count(w.def.name)) continue;
        EXPECT_EQ(at(after, w.def.name).position, w.position) << w.def.name;
        ++compared;
    }
    EXPECT_GT(compared, int(f.size()) / 2);

    // The rings: amber pixels in the view while shown, none once hidden.
    const int rings = amber_in_viewport(shot->substr(std::string("rigstudio: screenshot ").size()));
    const int hidden = amber_in_viewport(shot_off->substr(std::string("rigstudio: screenshot ").size()));
    EXPECT_GT(rings, 150) << "low-confidence rings drawn";
    EXPECT_EQ(hidden, 0);
}

// The Markers mode with the mouse: Ctrl+L, drag the left wrist's marker, Enter. The saved
// project has the wrist where the cursor left the marker (at its depth), the hand carried with
// it, the right side mirrored exactly, and the wrist pair locked.
TEST(GuiMarkers, DraggedWristMarkerCarriesTheHand) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/human.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start());
    const auto screen = widget_screen_positions(s.app);
    ASSERT_TRUE(screen.count("L_wrist_wdg"));
    s.press("ctrl+l");
    ASSERT_TRUE(s.app.seen_or_wait("hook button:ApplyMarkers").has_value()) << "the Markers mode did not open";
    const glm::vec2 from = screen.at("L_wrist_wdg"), to = from + glm::vec2(20.0f, 40.0f);
    s.drag(from, to, 4);
    s.press("Return");
    const auto applied = s.app.seen_or_wait("rigstudio: Markers applied: ");
    ASSERT_TRUE(applied.has_value());
    EXPECT_EQ(*applied, "rigstudio: Markers applied: 42 widgets moved");  // both wrists and hands
    s.press("ctrl+s");
    s.press("Return");
    const auto saved_line = s.app.seen_or_wait("rigstudio: Saved ");
    ASSERT_TRUE(saved_line.has_value());
    ASSERT_EQ(*saved_line, "rigstudio: Saved " + dir + "/human.rig.json");
    s.quit();

    const Project saved = load_project(dir + "/human.rig.json");
    const Scene fitted = open_scene(mesh);
    auto at = [](const WidgetSet& set, const std::string& n) { return set.widgets[set.find(n)]; };
    Camera camera;
    camera.set_view(View::Persp);
    camera.frame(fitted.bounds);
    const glm::vec3 wrist = at(saved.widgets, "L_wrist_wdg").position;
    const glm::vec3 on_screen = camera.project(wrist, 1280, 800);
    EXPECT_NEAR(on_screen.x, to.x, 1.5f);
    EXPECT_NEAR(on_screen.y, to.y, 1.5f);
    EXPECT_NEAR(on_screen.z, camera.project(at(fitted.project.widgets, "L_wrist_wdg").position, 1280, 800).z, 1e-4f);
    EXPECT_TRUE(at(saved.widgets, "L_wrist_wdg").locked && at(saved.widgets, "R_wrist_wdg").locked);
    EXPECT_EQ(at(saved.widgets, "R_wrist_wdg").position, mirror_point(wrist));
    // The hand went with the wrist; the elbow, whose marker stayed, did not move.
    const glm::vec3 moved = wrist - at(fitted.project.widgets, "L_wrist_wdg").position;
    const glm::vec3 finger = at(saved.widgets, "L_middle1_wdg").position - at(fitted.project.widgets, "L_middle1_wdg").position;
    EXPECT_GT(glm::dot(finger, moved), 0.5f * glm::dot(moved, moved));
    EXPECT_EQ(at(saved.widgets, "L_elbow_wdg").position, at(fitted.project.widgets, "L_elbow_wdg").position);
    EXPECT_FALSE(at(saved.widgets, "L_elbow_wdg").locked);
}
