// The document's fitting commands (core/document/document_fit.h) as the panel and keys issue
// them: a drag locks the widget and its partner, Auto-fit keeps locked widgets bit-identical and
// puts the others back where the fit puts them, Fit chain and Markers re-place what hangs from
// a moved widget, each is one undo step, locks go in the project file, and a mesh the fit
// cannot read still opens, saying why.
#include "core/document/document.h"
#include "core/document/document_fit.h"
#include "core/document/undo_stack.h"
#include "core/fit/upright.h"
#include "core/project/project.h"
#include "core/widgets/widget_groups.h"
#include "support/test_support.h"

#include <map>
#include <memory>

using namespace rs;

namespace {

std::unique_ptr<Document> open_sample(const std::string& name) {
    auto d = std::make_unique<Document>();
    EXPECT_TRUE(d->open(bundled_sample(name))) << d->status();
    return d;
}
int index(const Document& d, const std::string& name) { return d.widgets().find(name); }
glm::vec3 pos(const Document& d, const std::string& name) { return d.widgets().widgets[index(d, name)].position; }
bool locked(const Document& d, const std::string& name) { return d.widgets().widgets[index(d, name)].locked; }
void drag(Document& d, const std::string& name, const glm::vec3& by) {
    d.begin_edit();
    d.move_widget(index(d, name), pos(d, name) + 0.5f * by);
    d.move_widget(index(d, name), pos(d, name) + 0.5f * by);
    d.end_edit();
}

}  // namespace

TEST(DocumentFit, DraggedWidgetIsLockedWithItsPartnerAndUndoUnlocks) {
    auto d = open_sample("biped");
    EXPECT_EQ(locked_count(d->widgets()), 0);
    drag(*d, "L_elbow_wdg", {0.0f, 0.05f, -0.02f});
    EXPECT_TRUE(locked(*d, "L_elbow_wdg"));
    EXPECT_TRUE(locked(*d, "R_elbow_wdg"));
    EXPECT_EQ(locked_count(d->widgets()), 2);
    d->set_widget_position(index(*d, "C_chest_wdg"), pos(*d, "C_chest_wdg") + glm::vec3(0, 0.01f, 0));  // typed
    EXPECT_TRUE(locked(*d, "C_chest_wdg"));
    d->undo();
    d->undo();
    EXPECT_EQ(locked_count(d->widgets()), 0);
}

TEST(DocumentFit, GroupMovesLockEveryMovedWidget) {
    // A wrist dragged with its fingers (Children follow): the user placed all of them, so
    // Auto-fit keeps all of them (and their mirror partners), and nothing else.
    auto d = open_sample("biped");
    const std::vector<int> moving = widgets_to_move(d->widgets(), {index(*d, "L_wrist_wdg")}, true);
    ASSERT_EQ(moving.size(), 21u);  // the wrist and its 20 finger widgets
    d->begin_edit();
    d->move_widgets(moving, {0.0f, 0.03f, 0.0f});
    d->end_edit();
    EXPECT_EQ(locked_count(d->widgets()), 42);
    EXPECT_TRUE(locked(*d, "R_indexTip_wdg"));
    EXPECT_FALSE(locked(*d, "L_elbow_wdg"));
    d->undo();
    EXPECT_EQ(locked_count(d->widgets()), 0);
}

TEST(DocumentFit, AutoFitOnTheFittedSetMovesNothing) {
    for (const char* sample : {"biped", "quadruped"}) {
        auto d = open_sample(sample);
        const WidgetSet opened = d->widgets();
        EXPECT_EQ(auto_fit(*d), 0) << sample;
        EXPECT_EQ(d->status(), "Auto-fit: 0 widgets moved, 0 kept (locked)") << sample;
        EXPECT_TRUE(same_widgets(d->widgets(), opened)) << sample;
    }
}

TEST(DocumentFit, AutoFitKeepsLockedWidgetsAndRefitsTheRestAsOneUndoStep) {
    auto d = open_sample("biped");
    const WidgetSet fitted = d->widgets();
    const float h = d->scene().bounds.size().y;
    drag(*d, "L_elbow_wdg", {0.0f, 0.06f * h, -0.03f * h});  // placed by the user: kept
    const glm::vec3 elbow = pos(*d, "L_elbow_wdg"), r_elbow = pos(*d, "R_elbow_wdg");
    for (const char* w : {"L_knee_wdg", "C_chest_wdg", "C_head_wdg"}) {  // perturbed, then unlocked
        drag(*d, w, {0.04f * h, 0.03f * h, 0.02f * h});
        set_widget_locked(*d, index(*d, w), false);
    }
    const WidgetSet before = d->widgets();
    const int moved = auto_fit(*d);
    // The locked pair is bit-identical; the perturbed widgets are back at the fitted positions,
    // and so is every widget that does not hang from the arm.
    EXPECT_EQ(pos(*d, "L_elbow_wdg"), elbow);
    EXPECT_EQ(pos(*d, "R_elbow_wdg"), r_elbow);
    for (size_t i = 0; i < fitted.size(); ++i) {
        const std::string& m = fitted.widgets[i].def.module;
        if (m == "L_arm" || m == "R_arm" || m == "L_hand" || m == "R_hand") continue;
        EXPECT_EQ(d->widgets().widgets[i].position, fitted.widgets[i].position) << fitted.widgets[i].def.name;
    }
    EXPECT_EQ(pos(*d, "L_knee_wdg"), fitted.widgets[fitted.find("L_knee_wdg")].position);
    EXPECT_EQ(pos(*d, "R_knee_wdg"), fitted.widgets[fitted.find("R_knee_wdg")].position);
    // Moved: the knee pair, the chest and the head (at least).
    EXPECT_GE(moved, 4);
    EXPECT_EQ(d->status(), "Auto-fit: " + std::to_string(moved) + " widgets moved, 2 kept (locked)");
    // One undo step back to exactly the perturbed state, and redo forward again.
    const WidgetSet after = d->widgets();
    d->undo();
    EXPECT_TRUE(same_widgets(d->widgets(), before));
    d->redo();
    EXPECT_TRUE(same_widgets(d->widgets(), after));
}

TEST(DocumentFit, UnlockAllThenAutoFitRestoresTheFit) {
    auto d = open_sample("quadruped");
    const WidgetSet fitted = d->widgets();
    drag(*d, "L_elbow_wdg", {0.0f, 0.05f, 0.0f});
    drag(*d, "C_tail3_wdg", {0.0f, 0.04f, 0.0f});
    EXPECT_EQ(locked_count(d->widgets()), 3);
    unlock_all(*d);
    EXPECT_EQ(locked_count(d->widgets()), 0);
    EXPECT_EQ(auto_fit(*d), 3);
    for (size_t i = 0; i < fitted.size(); ++i)
        EXPECT_EQ(d->widgets().widgets[i].position, fitted.widgets[i].position) << fitted.widgets[i].def.name;
}

TEST(DocumentFit, FitChainReplacesTheArmBetweenItsRootAndTheMovedWrist) {
    auto d = open_sample("biped");
    const float h = d->scene().bounds.size().y;
    const glm::vec3 elbow = pos(*d, "L_elbow_wdg"), clavicle = pos(*d, "L_clavicle_wdg");
    drag(*d, "L_wrist_wdg", {0.0f, -0.08f * h, 0.04f * h});
    const glm::vec3 wrist = pos(*d, "L_wrist_wdg");
    const WidgetSet before = d->widgets();
    ASSERT_TRUE(fit_chain(*d, index(*d, "R_wrist_wdg")));  // a right end: its left partner drives
    EXPECT_EQ(pos(*d, "L_wrist_wdg"), wrist);
    EXPECT_EQ(pos(*d, "L_clavicle_wdg"), clavicle);
    EXPECT_GT(glm::length(pos(*d, "L_elbow_wdg") - elbow), 0.01f * h);
    EXPECT_GT(elbow.y - pos(*d, "L_elbow_wdg").y, 0.01f * h);  // the elbow went down with the wrist
    const glm::vec3 e = pos(*d, "L_elbow_wdg");
    EXPECT_EQ(pos(*d, "R_elbow_wdg"), glm::vec3(-e.x, e.y, e.z));
    EXPECT_NE(d->status().find("Fit chain: 4 widgets re-placed up to L_wrist_wdg"), std::string::npos) << d->status();
    d->undo();
    EXPECT_TRUE(same_widgets(d->widgets(), before));
    EXPECT_FALSE(fit_chain(*d, index(*d, "C_root_wdg")));
    EXPECT_FALSE(fit_chain(*d, -1));
    EXPECT_TRUE(same_widgets(d->widgets(), before));
}

TEST(DocumentFit, MarkersApplyAsOneStepAndLockWhatTheUserMoved) {
    auto d = open_sample("biped");
    const float h = d->scene().bounds.size().y;
    const WidgetSet before = d->widgets();
    std::vector<Marker> markers = make_markers(d->widgets());
    int wrist = -1;
    for (size_t i = 0; i < markers.size(); ++i)
        if (markers[i].widget == "L_wrist_wdg") wrist = int(i);
    ASSERT_GE(wrist, 0);
    const glm::vec3 target = markers[wrist].position + glm::vec3(0.0f, -0.05f * h, 0.02f * h);
    move_marker(markers, d->widgets(), wrist, target);
    EXPECT_EQ(apply_markers(*d, markers), 42);  // both wrists and both hands (20 widgets each)
    EXPECT_EQ(d->status(), "Markers applied: 42 widgets moved");
    EXPECT_EQ(pos(*d, "L_wrist_wdg"), target);
    EXPECT_TRUE(locked(*d, "L_wrist_wdg"));
    EXPECT_TRUE(locked(*d, "R_wrist_wdg"));
    EXPECT_FALSE(locked(*d, "L_elbow_wdg"));  // its marker did not move
    EXPECT_EQ(locked_count(d->widgets()), 2);
    d->undo();
    EXPECT_TRUE(same_widgets(d->widgets(), before));
}

TEST(DocumentFit, LocksAreSavedAndOldProjectsLoadUnlocked) {
    auto d = open_sample("biped");
    drag(*d, "L_knee_wdg", {0.0f, 0.03f, 0.0f});
    const std::string dir = test::temp_dir();
    ASSERT_TRUE(d->save_as(dir + "/locks.rig.json"));
    const std::string text = test::read_file(dir + "/locks.rig.json");
    Project p = load_project(dir + "/locks.rig.json");
    EXPECT_TRUE(p.widgets.widgets[p.widgets.find("L_knee_wdg")].locked);
    EXPECT_TRUE(p.widgets.widgets[p.widgets.find("R_knee_wdg")].locked);
    int n = 0;
    for (const Widget& w : p.widgets.widgets) n += w.locked;
    EXPECT_EQ(n, 2);
    // A project written before locks has no "locked" keys: every widget loads unlocked.
    std::string old = text;
    for (size_t at; (at = old.find("\"locked\": true,")) != std::string::npos;) old.erase(at, 15);
    for (size_t at; (at = old.find("\"locked\":true,")) != std::string::npos;) old.erase(at, 14);
    ASSERT_EQ(old.find("locked"), std::string::npos) << "the test's edit missed a key";
    const Project q = project_from_json(old, dir + "/old.rig.json");
    for (const Widget& w : q.widgets.widgets) EXPECT_FALSE(w.locked) << w.def.name;
}

TEST(DocumentFit, TheLeastSureWidgetsComeFromTheFit) {
    auto d = open_sample("quadruped");
    const auto least = least_sure_widgets(*d, 5);
    ASSERT_EQ(least.size(), 5u);
    for (size_t i = 0; i < least.size(); ++i) {
        const Widget& w = d->widgets().widgets[least[i].first];
        EXPECT_NE(w.def.side, Side::Right) << w.def.name;
        EXPECT_EQ(least[i].second, d->scene().fit.confidence.at(w.def.name));
        if (i) {
            EXPECT_LE(least[i - 1].second, least[i].second);
        }
    }
    // A low-confidence widget the user drags is no longer marked: the user placed it.
    const std::vector<int> low = low_confidence_widgets(*d);
    ASSERT_FALSE(low.empty());
    const std::string name = d->widgets().widgets[low.front()].def.name;
    drag(*d, name, {0.0f, 0.01f, 0.0f});
    for (int i : low_confidence_widgets(*d)) EXPECT_NE(d->widgets().widgets[i].def.name, name);
}

TEST(DocumentFit, ASphereOpensWithTheReasonTheFitWasSkipped) {
    const std::string dir = test::temp_dir();
    std::string obj;
    const int rings = 12, segments = 24;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const float th = 3.14159265f * r / rings, ph = 2.0f * 3.14159265f * s / segments;
            obj += "v " + std::to_string(std::sin(th) * std::cos(ph)) + " " + std::to_string(1.0f + std::cos(th)) + " " +
                   std::to_string(std::sin(th) * std::sin(ph)) + "\n";
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const int a = r * segments + s + 1, b = r * segments + (s + 1) % segments + 1, c = a + segments, e = b + segments;
            obj += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
            obj += "f " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(e) + "\n";
        }
    test::write_file(dir + "/ball.obj", obj);
    Document d;
    ASSERT_TRUE(d.open(dir + "/ball.obj")) << d.status();
    EXPECT_FALSE(d.status_is_error());
    EXPECT_NE(d.status().find("; fit skipped: "), std::string::npos) << d.status();
    EXPECT_FALSE(d.scene().fit.fitted);
    const WidgetSet placed = d.widgets();
    EXPECT_EQ(auto_fit(d), 0);  // nothing to fit to: the widgets stay
    EXPECT_NE(d.status().find("Auto-fit: fit skipped"), std::string::npos) << d.status();
    EXPECT_TRUE(same_widgets(d.widgets(), placed));
}

// Undo of an Auto-fit brings back the confidence the widgets had before it, not only their
// places (the Fit panel's least-sure list and the viewport's rings read it); redo the fit's.
TEST(DocumentFit, UndoOfAutoFitBringsBackTheConfidence) {
    auto d = open_sample("quadruped");
    const std::map<std::string, float> opened = d->scene().fit.confidence;
    ASSERT_FALSE(opened.empty());
    // Inject a different report (as a file's saved widgets without one would open), so that
    // the fit's own numbers tell apart before and after.
    WidgetSet set = d->widgets();
    FitReport none;
    d->replace_widgets(set, "report cleared", none);
    EXPECT_TRUE(d->scene().fit.confidence.empty());
    drag(*d, "C_tail3_wdg", {0.0f, 0.04f, 0.0f});
    unlock_all(*d);
    EXPECT_GE(auto_fit(*d), 1);
    const std::map<std::string, float> fitted = d->scene().fit.confidence;
    EXPECT_EQ(fitted.size(), opened.size());
    d->undo();
    EXPECT_TRUE(d->scene().fit.confidence.empty()) << "undo keeps the fit's confidence";
    d->redo();
    EXPECT_EQ(d->scene().fit.confidence, fitted);
    d->undo();
    d->undo();  // the unlock
    d->undo();  // the drag
    d->undo();  // the cleared report
    EXPECT_EQ(d->scene().fit.confidence, opened);
}

// Turn (the Fit panel's Turn buttons): spot opens turned 180 degrees by its shape, and the
// status says so; turned around by hand it faces as its file does, with the widgets fitted as
// opening it with +Z front fits them, and turned around again it is back exactly where the
// shape put it. The rig goes, the widget history is cleared, the edit is unsaved, and the
// project keeps the turn.
TEST(DocumentFit, TurnAroundRefitsTheTurnedMeshAndTurningBackRestoresIt) {
    const std::string spot = test::shared_asset("spot.obj");
    if (spot.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    Document d;
    ASSERT_TRUE(d.open(spot));
    ASSERT_EQ(d.scene().project.turn, 2);
    EXPECT_NE(d.status().find("template quadruped); turned 180 degrees about up to face +Z"), std::string::npos) << d.status();
    const Scene opened = d.scene();
    drag(d, "L_elbow_wdg", {0.0f, 0.05f, 0.0f});
    ASSERT_TRUE(d.build_rig());
    ASSERT_TRUE(d.turn_character(2));
    EXPECT_FALSE(d.rig_mode());
    EXPECT_TRUE(d.dirty());
    EXPECT_EQ(d.scene().project.turn, 0);
    EXPECT_EQ(d.status().rfind("Turned 180 degrees about up by hand", 0), 0u) << d.status();
    OpenOptions as_file;
    as_file.axes = Axes{};
    const Scene file = open_scene(spot, as_file);
    for (size_t v = 0; v < file.mesh.vertex_count(); v += 7) ASSERT_LT(glm::length(d.scene().mesh.positions[v] - file.mesh.positions[v]), 1e-5f);
    ASSERT_EQ(d.widgets().widgets.size(), file.project.widgets.widgets.size());
    for (size_t w = 0; w < file.project.widgets.widgets.size(); ++w)
        EXPECT_LT(glm::length(d.widgets().widgets[w].position - file.project.widgets.widgets[w].position), 1e-5f);
    d.undo();  // nothing to undo: the drag was for the other facing
    EXPECT_LT(glm::length(pos(d, "L_elbow_wdg") - file.project.widgets.widgets[size_t(index(d, "L_elbow_wdg"))].position), 1e-6f);
    ASSERT_TRUE(d.turn_character(2));
    EXPECT_EQ(d.scene().project.turn, 2);
    for (size_t w = 0; w < opened.project.widgets.widgets.size(); ++w)
        EXPECT_LT(glm::length(d.widgets().widgets[w].position - opened.project.widgets.widgets[w].position), 1e-5f);
    // A quarter turn to its left: the mesh's +Z (its front) goes to +X.
    ASSERT_TRUE(d.turn_character(1));
    EXPECT_EQ(d.scene().project.turn, 3);
    EXPECT_NEAR(d.scene().bounds.size().x, opened.bounds.size().z, 1e-4f);
    const std::string project = test::temp_dir() + "/spot.rig.json";
    ASSERT_TRUE(d.save_as(project));
    EXPECT_NE(test::read_file(project).find("\"turn\": 270"), std::string::npos);
}

TEST(DocumentFit, ReadingAZUpObjPlusYUpLaysItDownAndPlusZUpStandsItAgainAsOpened) {
    const std::string spot = test::shared_asset("spot.obj");
    if (spot.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    // spot laid face down, as a +Z-up file has it: opened, it is read +Z up and turned 180.
    const std::string z_up = test::moved_obj(spot, [](glm::vec3 p) { return glm::vec3(p.x, -p.z, p.y); }, "z_up");
    Document d;
    ASSERT_TRUE(d.open(z_up));
    ASSERT_EQ(d.scene().project.axes.up, "+Z");
    const Scene opened = d.scene();
    drag(d, "L_elbow_wdg", {0.0f, 0.05f, 0.0f});
    const size_t before_arm = d.widgets().size();
    d.add_part("arm", "C_chest_wdg", "extra");  // a part added by hand: its widgets (both sides) go
    const size_t arm = d.widgets().size() - before_arm;
    ASSERT_GT(arm, 0u);
    ASSERT_TRUE(d.build_rig());
    // Read +Y up by hand: it lies, its length now up.
    ASSERT_TRUE(d.reread_character(Axes{}));
    EXPECT_NE(d.status().find("(" + std::to_string(arm) + " widgets of parts added by hand dropped"), std::string::npos) << d.status();
    EXPECT_FALSE(d.rig_mode());
    EXPECT_TRUE(d.dirty());
    EXPECT_EQ(d.scene().project.axes.up, "+Y");
    EXPECT_EQ(d.status().rfind("Read +Y up, front +Z by hand: the template placed and fitted again", 0), 0u) << d.status();
    EXPECT_NEAR(d.scene().bounds.size().y, opened.bounds.size().z, 1e-4f);
    EXPECT_NEAR(d.scene().bounds.size().z, opened.bounds.size().y, 1e-4f);
    // Read +Z up again: the mesh, the facing, the template and every widget as opened.
    ASSERT_TRUE(d.reread_character(z_up_axes()));
    EXPECT_EQ(d.scene().project.axes.up, "+Z");
    EXPECT_EQ(d.scene().project.axes.front, "-Y");
    EXPECT_EQ(d.scene().project.turn, 2);
    EXPECT_EQ(d.scene().project.template_name, "quadruped");
    EXPECT_NE(d.status().find("by hand: the template placed and fitted again; turned 180 degrees about up to face +Z"), std::string::npos)
        << d.status();
    ASSERT_EQ(d.scene().mesh.vertex_count(), opened.mesh.vertex_count());
    for (size_t v = 0; v < opened.mesh.vertex_count(); ++v) ASSERT_LT(glm::length(d.scene().mesh.positions[v] - opened.mesh.positions[v]), 1e-5f);
    ASSERT_EQ(d.widgets().widgets.size(), opened.project.widgets.widgets.size());
    for (size_t w = 0; w < opened.project.widgets.widgets.size(); ++w)
        EXPECT_LT(glm::length(d.widgets().widgets[w].position - opened.project.widgets.widgets[w].position), 1e-5f);
    const std::string project = test::temp_dir() + "/spot_z_up.rig.json";
    ASSERT_TRUE(d.save_as(project));
    const Scene reopened = open_scene(project);
    EXPECT_EQ(reopened.project.axes.up, "+Z");
    for (size_t v = 0; v < opened.mesh.vertex_count(); v += 13) EXPECT_LT(glm::length(reopened.mesh.positions[v] - opened.mesh.positions[v]), 1e-5f);
}

TEST(DocumentFit, AFaceDownCharacterTheLegsLeaveLyingIsStoodUpByReadingItPlusZUp) {
    const std::string george = test::shared_asset("Quaternius_George.glb");
    if (george.empty()) GTEST_SKIP() << "../shared/assets is absent (fresh clone): skipped";
    // George laid face down as a +Z-up OBJ has it: its short legs reach as high either way, so
    // it opens lying (core/fit/upright.h); the user picks Up +Z.
    const Scene standing = open_scene(george);
    Mesh lying = standing.mesh;
    for (glm::vec3& p : lying.positions) p = glm::vec3(p.x, -p.z, p.y);
    const std::string obj = test::write_obj(lying, test::temp_dir() + "/george_z_up.obj");
    Document d;
    ASSERT_TRUE(d.open(obj));
    ASSERT_EQ(d.scene().project.axes.up, "+Y");
    const std::string template_lying = d.scene().project.template_name;
    ASSERT_TRUE(d.reread_character(z_up_axes()));
    EXPECT_EQ(d.scene().project.axes.up, "+Z");
    EXPECT_EQ(d.scene().project.template_name, "biped");
    const std::string read = "Read +Z up, front -Y by hand: the ";
    const std::string said = template_lying == "biped" ? "template" : "biped template (was " + template_lying + ")";
    EXPECT_EQ(d.status().rfind(read + said + " placed and fitted again", 0), 0u) << d.status();
    EXPECT_EQ(d.status().find("dropped"), std::string::npos) << d.status();  // no parts were added by hand
    // Standing as the glTF file stands (its own facing and plane found again), fitted as it.
    ASSERT_EQ(d.scene().mesh.vertex_count(), standing.mesh.vertex_count());
    const float diagonal = glm::length(standing.bounds.size());
    for (size_t v = 0; v < standing.mesh.vertex_count(); v += 7)
        ASSERT_LT(glm::length(d.scene().mesh.positions[v] - standing.mesh.positions[v]), 1e-5f * diagonal);
    EXPECT_LT(test::worst_widget_gap(d.scene().project, standing.project), 1e-4f * diagonal);
}
