// `rigstudio build`: the report scripts rely on, the saved project, and bad widgets.
#include "core/base/json_util.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <fstream>
#include <set>

using namespace rs;

TEST(CliBuild, ReportHasJointsControlsModulesChecksTimings) {
    const std::string dir = test::temp_dir();
    const auto r = test::run_rigstudio("build '" + bundled_sample("biped") + "' --report '" + dir + "/report.json' --save '" + dir + "/b.rig.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = parse_json(test::read_file(dir + "/report.json"), "report.json");
    EXPECT_EQ(j["template"], "biped");
    EXPECT_EQ(j["joints"].size(), 74u);
    std::set<std::string> joints;
    for (const auto& jt : j["joints"]) {
        joints.insert(jt["name"].get<std::string>());
        ASSERT_EQ(jt["position"].size(), 3u);
        if (!jt["parent"].is_null()) {
            EXPECT_TRUE(joints.count(jt["parent"].get<std::string>())) << "parents come first";
        }
    }
    EXPECT_TRUE(joints.count("L_forearmTwist1_jnt"));
    std::set<std::string> kinds, modules;
    bool foot_roll = false;
    for (const auto& c : j["controls"]) {
        kinds.insert(c["kind"].get<std::string>());
        for (const auto& a : c["attributes"])
            if (c["name"] == "L_legIk_ctrl" && a["name"] == "footRoll") {
                foot_roll = true;
                EXPECT_EQ(a["min"], -180);
                EXPECT_EQ(a["max"], 180);
                EXPECT_EQ(a["default"], 0);
            }
    }
    EXPECT_TRUE(foot_roll);
    for (const char* k : {"root", "body", "fk", "ik", "pole", "hips", "chest", "head", "switch"}) EXPECT_TRUE(kinds.count(k)) << k;
    for (const auto& m : j["modules"]) modules.insert(m["name"].get<std::string>());
    EXPECT_EQ(modules, (std::set<std::string>{"C_root", "C_spine", "C_neck", "L_arm", "R_arm", "L_hand", "R_hand", "L_leg", "R_leg"}));
    EXPECT_TRUE(j["checks"].is_array());
    for (const char* stage : {"load", "checks", "skeleton", "modules", "build"}) EXPECT_TRUE(j["timings_ms"].contains(stage)) << stage;
    for (const auto& [stage, ms] : j["timings_ms"].items()) EXPECT_GE(ms.get<double>(), 0.0) << stage;  // speed: tests/bench/rig_bench
    EXPECT_EQ(load_project(dir + "/b.rig.json").widgets.size(), 76u);
}

TEST(CliBuild, ZeroLengthBoneExitsOneNamingBothWidgets) {
    const std::string dir = test::temp_dir();
    const Scene scene = open_scene(bundled_sample("quadruped"));
    const glm::vec3 hip = scene.project.widgets.widgets[scene.project.widgets.find("L_hip_wdg")].position;
    test::write_file(dir + "/w.json", R"({"widgets":[{"name":"L_stifle_wdg","position":[)" + std::to_string(hip.x) + "," +
                                          std::to_string(hip.y) + "," + std::to_string(hip.z) + "]}]}");
    const auto r = test::run_rigstudio("build '" + bundled_sample("quadruped") + "' --widgets '" + dir + "/w.json' --report '" + dir + "/r.json'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("L_stifle_wdg"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("L_hip_wdg"), std::string::npos) << r.err;
    EXPECT_FALSE(std::ifstream(dir + "/r.json").good());  // no report for a rig that was not built
}
