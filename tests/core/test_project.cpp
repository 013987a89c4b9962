// Project files: save -> load -> save is byte-identical; bad files are reported.
#include "core/base/input_error.h"
#include "core/pose/named_pose.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/widgets/widgets_file.h"
#include "support/test_support.h"

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

using namespace rs;

TEST(Project, SaveLoadSaveGivesIdenticalFiles) {
    Scene scene = open_scene(bundled_sample("biped"));
    const int elbow = scene.project.widgets.find("L_elbow_wdg");
    ASSERT_GE(elbow, 0);
    scene.project.widgets.move(elbow, scene.project.widgets.widgets[elbow].position + glm::vec3(0.1f, 0.0333f, -0.01f));
    scene.project.axes = Axes{"+Z", "+Y"};
    const std::string dir = test::temp_dir();
    save_project(scene.project, dir + "/a.rig.json");
    const Project loaded = load_project(dir + "/a.rig.json");
    save_project(loaded, dir + "/b.rig.json");
    EXPECT_EQ(test::read_file(dir + "/a.rig.json"), test::read_file(dir + "/b.rig.json"));
    ASSERT_EQ(loaded.widgets.size(), scene.project.widgets.size());
    for (size_t i = 0; i < loaded.widgets.size(); ++i) {
        EXPECT_EQ(loaded.widgets.widgets[i].def.name, scene.project.widgets.widgets[i].def.name);
        EXPECT_EQ(loaded.widgets.widgets[i].position, scene.project.widgets.widgets[i].position);  // exact
    }
    EXPECT_EQ(std::filesystem::path(loaded.mesh_path), std::filesystem::path(bundled_sample("biped")).lexically_normal());
}

TEST(Project, ReopeningRestoresWidgetsAndMesh) {
    Scene scene = open_scene(bundled_sample("quadruped"));
    const int ear = scene.project.widgets.find("L_ear1_wdg");
    ASSERT_GE(ear, 0);
    scene.project.widgets.move(ear, {0.2f, 0.7f, 0.3f});
    const std::string path = test::temp_dir() + "/dog.rig.json";
    save_project(scene.project, path);
    const Scene reopened = open_scene(path);
    EXPECT_EQ(reopened.project.template_name, "quadruped");
    EXPECT_EQ(reopened.mesh.vertex_count(), scene.mesh.vertex_count());
    EXPECT_EQ(reopened.project.widgets.widgets[ear].position, glm::vec3(0.2f, 0.7f, 0.3f));
    const int partner = reopened.project.widgets.find("R_ear1_wdg");
    EXPECT_EQ(reopened.project.widgets.widgets[partner].position, glm::vec3(-0.2f, 0.7f, 0.3f));
}

// Projects store each widget's module type; one written before that (no "type") still loads,
// its types read once from the module names, and builds the same rig.
TEST(Project, StoresModuleTypesAndLoadsOldProjectsWithout) {
    Scene scene = open_scene(bundled_sample("quadruped"));
    const std::string dir = test::temp_dir();
    save_project(scene.project, dir + "/typed.rig.json");
    std::string text = test::read_file(dir + "/typed.rig.json");
    EXPECT_NE(text.find("\"type\": \"frontLeg\""), std::string::npos);
    const Project typed = load_project(dir + "/typed.rig.json");
    // The same file as an old version wrote it: no "type" on any widget.
    size_t removed = 0;
    std::function<void(nlohmann::json&)> strip = [&](nlohmann::json& j) {
        if (j.is_object() && j.contains("module")) removed += j.erase("type");
        if (j.is_structured())
            for (auto& child : j) strip(child);
    };
    nlohmann::json file = nlohmann::json::parse(text);
    strip(file);
    EXPECT_EQ(removed, scene.project.widgets.size());
    text = file.dump(2);
    test::write_file(dir + "/old.rig.json", text);
    const Project old = load_project(dir + "/old.rig.json");
    ASSERT_EQ(old.widgets.size(), typed.widgets.size());
    for (size_t i = 0; i < old.widgets.size(); ++i) EXPECT_EQ(old.widgets.widgets[i].def.type, typed.widgets.widgets[i].def.type);
    ASSERT_GE(old.widgets.find("L_scapula_wdg"), 0);
    EXPECT_EQ(old.widgets.widgets[old.widgets.find("L_scapula_wdg")].def.type, "frontLeg");
}

// A format-1 project was saved when a hind leg's hockSpring defaulted to 28% (now 100%), and a
// pose keeps only what differs from the default: opened, its poses and the clips that animate
// a hind leg's IK control keep 28, so the hock lands where it was saved; a format-2 file is
// read as it is.
TEST(Project, FormatOneProjectsKeepTheirHockSpring) {
    Scene scene = open_scene(bundled_sample("quadruped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    const float lift = 0.15f * rig.height;
    scene.project.pose.controls["L_hindLegIk_ctrl"].translate = {0.0f, lift, 0.0f};
    scene.project.library.push_back({"lifted", scene.project.pose, ""});
    Clip clip;
    clip.controls["L_hindLegIk_ctrl"].channels[1].set_key(1.0f, lift, Interpolation::Linear);
    scene.project.clips.push_back(clip);
    const std::string dir = test::temp_dir();
    save_project(scene.project, dir + "/new.rig.json");
    nlohmann::json file = nlohmann::json::parse(test::read_file(dir + "/new.rig.json"));
    EXPECT_EQ(file["version"], 2);
    file["version"] = 1;
    test::write_file(dir + "/old.rig.json", file.dump(2));

    const Project old = load_project(dir + "/old.rig.json"), current = load_project(dir + "/new.rig.json");
    for (const char* leg : {"L_hindLegIk_ctrl", "R_hindLegIk_ctrl"}) {
        SCOPED_TRACE(leg);
        ASSERT_TRUE(old.pose.controls.count(leg));
        EXPECT_EQ(old.pose.controls.at(leg).attributes.at("hockSpring"), 28.0f);
        EXPECT_EQ(old.library[0].pose.controls.at(leg).attributes.at("hockSpring"), 28.0f);
        EXPECT_EQ(current.pose.controls.count(leg) ? current.pose.controls.at(leg).attributes.count("hockSpring") : 0u, 0u);
    }
    // Only the hind leg the clip animates gets the key, stepped at the clip's start.
    const AnimCurve& key = old.clips[0].controls.at("L_hindLegIk_ctrl").attributes.at("hockSpring");
    ASSERT_EQ(key.keys.size(), 1u);
    EXPECT_EQ(key.keys[0].frame, 1.0f);
    EXPECT_EQ(key.keys[0].value, 28.0f);
    EXPECT_FALSE(old.clips[0].controls.count("R_hindLegIk_ctrl"));
    EXPECT_FALSE(current.clips[0].controls.at("L_hindLegIk_ctrl").attributes.count("hockSpring"));

    // The hock where format 1 had it: 28%, not the new default's place.
    RigState state;
    state.resize(rig);
    const auto hock = [&](const NamedPose& pose) {
        evaluate(rig, resolve_pose(rig, pose, "test"), state);
        return glm::vec3(state.world[rig.deform_nodes[size_t(rig.skeleton.find("L_hock_jnt"))]][3]);
    };
    NamedPose at28 = scene.project.pose;
    at28.controls["L_hindLegIk_ctrl"].attributes["hockSpring"] = 28.0f;
    EXPECT_LT(glm::length(hock(old.pose) - hock(at28)), 1e-6f * rig.height);
    EXPECT_GT(glm::length(hock(current.pose) - hock(at28)), 0.01f * rig.height);  // the defaults differ there
}

TEST(Project, BadProjectFilesAreReported) {
    const std::string dir = test::temp_dir();
    auto error_of = [&](const std::string& name, const std::string& text) -> std::string {
        test::write_file(dir + "/" + name, text);
        try {
            load_project(dir + "/" + name);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(error_of("a.rig.json", "{ not json").find("a.rig.json: not valid JSON"), std::string::npos);
    EXPECT_NE(error_of("b.rig.json", R"({"format":"other"})").find("not a RigStudio project"), std::string::npos);
    EXPECT_NE(error_of("c.rig.json", R"({"format":"rigstudio-project","version":1,"widgets":[
        {"name":"C_hips_wdg","position":[0,"x",0]}]})").find("'C_hips_wdg' position"), std::string::npos);
    EXPECT_NE(error_of("d.rig.json", R"({"format":"rigstudio-project","version":1,"widgets":[
        {"name":"C_hips_wdg","parent":"C_nope_wdg","position":[0,1,0]}]})").find("'C_nope_wdg'"), std::string::npos);
}

TEST(Project, SavingOverAnUnwritablePathKeepsTheOldFile) {
    Scene scene = open_scene(bundled_sample("biped"));
    const std::string dir = test::temp_dir();
    const std::string path = dir + "/keep.rig.json";
    save_project(scene.project, path);
    const std::string before = test::read_file(path);
    EXPECT_THROW(save_project(scene.project, dir + "/no/such/dir/x.rig.json"), InputError);
    EXPECT_EQ(test::read_file(path), before);
    for (const auto& entry : std::filesystem::directory_iterator(dir))  // no temporary left behind
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos);
}

TEST(WidgetsFile, RoundTripAndUnknownNames) {
    Scene scene = open_scene(bundled_sample("biped"));
    const std::string dir = test::temp_dir();
    WidgetSet moved = scene.project.widgets;
    moved.widgets[moved.find("L_knee_wdg")].position = {0.3f, 0.4f, 0.5f};
    save_widgets_file(moved, "biped", dir + "/w.json");
    WidgetSet target = scene.project.widgets;
    apply_widgets_file(target, dir + "/w.json");
    EXPECT_EQ(target.widgets[target.find("L_knee_wdg")].position, glm::vec3(0.3f, 0.4f, 0.5f));

    test::write_file(dir + "/bad.json", R"({"template":"biped","widgets":[{"name":"L_tail_wdg","position":[0,0,0]}]})");
    WidgetSet untouched = scene.project.widgets;
    try {
        apply_widgets_file(untouched, dir + "/bad.json");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'L_tail_wdg' is not in the template"), std::string::npos);
    }
}

TEST(Scene, TemplateIsGuessedFromProportions) {
    EXPECT_EQ(open_scene(bundled_sample("biped")).project.template_name, "biped");
    EXPECT_EQ(open_scene(bundled_sample("quadruped")).project.template_name, "quadruped");
}
