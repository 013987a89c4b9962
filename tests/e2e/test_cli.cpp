// The command line as a user or a script meets it: exit statuses, messages, output files.
#include "core/base/json_util.h"
#include "core/project/scene.h"
#include "support/test_support.h"

#include <algorithm>
#include <fstream>

using namespace rs;

TEST(Cli, HelpAndVersion) {
    const auto help = test::run_rigstudio("--help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("rigstudio render FILE --out IMAGE.png"), std::string::npos);
    const auto version = test::run_rigstudio("--version");
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_EQ(version.out, std::string("rigstudio ") + RIGSTUDIO_VERSION + "\n");
}

TEST(Cli, BadUsageExitsTwo) {
    EXPECT_EQ(test::run_rigstudio("widgets").exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("render x.glb").exit_code, 2);  // no --out
    const auto r = test::run_rigstudio("widgets x.glb --out y.json --frobnicate");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("unknown option --frobnicate"), std::string::npos);
    EXPECT_EQ(test::run_rigstudio("render a.glb --out b.png --size 10").exit_code, 2);
}

TEST(Cli, BadInputExitsOneWithOneLine) {
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/broken.glb", "glTFnot really");
    const auto r = test::run_rigstudio("widgets '" + dir + "/broken.glb' --out '" + dir + "/w.json'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("broken.glb: not a readable glTF"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::ifstream(dir + "/w.json").good());  // nothing half-written

    const auto t = test::run_rigstudio("widgets '" + bundled_sample("biped") + "' --template centaur --out '" + dir + "/w.json'");
    EXPECT_EQ(t.exit_code, 1);
    EXPECT_NE(t.err.find("centaur"), std::string::npos) << t.err;

    const auto a = test::run_rigstudio("widgets '" + bundled_sample("biped") + "' --up +X --front +X --out '" + dir + "/w.json'");
    EXPECT_EQ(a.exit_code, 1);
    EXPECT_NE(a.err.find("perpendicular"), std::string::npos) << a.err;
}

TEST(Cli, WidgetsCommandWritesPlacedWidgets) {
    const std::string out = test::temp_dir() + "/w.json";
    const auto r = test::run_rigstudio("widgets '" + bundled_sample("quadruped") + "' --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = parse_json(test::read_file(out), out);
    EXPECT_EQ(j["template"], "quadruped");
    const Scene scene = open_scene(bundled_sample("quadruped"));
    ASSERT_EQ(j["widgets"].size(), scene.project.widgets.size());
    for (size_t i = 0; i < j["widgets"].size(); ++i) {
        const auto& w = j["widgets"][i];
        EXPECT_EQ(w["name"], scene.project.widgets.widgets[i].def.name);
        EXPECT_EQ(w["side"], side_name(scene.project.widgets.widgets[i].def.side));
        EXPECT_FLOAT_EQ(w["position"][1].get<float>(), scene.project.widgets.widgets[i].position.y);
    }
}

TEST(Cli, AnOffCentreCharacterIsMovedOntoItsMirrorPlaneAndFitsAsCentred) {
    RS_REQUIRE_SHARED_ASSET(spot, "spot.obj");
    const std::string dir = test::temp_dir();
    const auto centred = test::run_rigstudio("widgets '" + spot + "' --front -Z --out '" + dir + "/centred.json'");
    ASSERT_EQ(centred.exit_code, 0) << centred.err;
    EXPECT_EQ(centred.err.find("mirror plane"), std::string::npos) << centred.err;
    // 0.3 along the file's +X; spot faces -Z, so in RigStudio's frame the plane is at x = -0.3.
    const std::string off = test::shifted_obj(spot, 0.3f);
    const auto r = test::run_rigstudio("build '" + off + "' --front -Z --save '" + dir + "/off.rig.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE((r.out + r.err).find("mirror plane was at x = -0.3"), std::string::npos) << r.out << r.err;
    const json project = parse_json(test::read_file(dir + "/off.rig.json"), "off.rig.json");
    EXPECT_NEAR(project["axes"]["mirror_x"].get<float>(), -0.3f, 1e-4f);
    const json a = parse_json(test::read_file(dir + "/centred.json"), "centred.json");
    ASSERT_EQ(a["widgets"].size(), project["widgets"].size());
    float worst = 0.0f;
    for (size_t i = 0; i < a["widgets"].size(); ++i)
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(a["widgets"][i]["position"][k].get<float>() - project["widgets"][i]["position"][k].get<float>()));
    EXPECT_LT(worst, 1e-4f);  // spot is 2.2 across: every widget where it is on the centred spot
}

TEST(Cli, WidgetsFileTakesPositionsAndBipedTemplateOnSharedCharacter) {
    RS_REQUIRE_SHARED_ASSET(cesium, "CesiumMan.glb");
    const std::string dir = test::temp_dir();
    test::write_file(dir + "/in.json", R"({"template":"biped","widgets":[{"name":"L_knee_wdg","position":[0.08,0.35,0.07]}]})");
    const auto r = test::run_rigstudio("widgets '" + cesium + "' --template biped --widgets '" + dir + "/in.json' --out '" + dir + "/out.json'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = parse_json(test::read_file(dir + "/out.json"), "out.json");
    bool found = false;
    for (const auto& w : j["widgets"])
        if (w["name"] == "L_knee_wdg") {
            found = true;
            EXPECT_FLOAT_EQ(w["position"][0].get<float>(), 0.08f);
            EXPECT_FLOAT_EQ(w["position"][1].get<float>(), 0.35f);
        }
    EXPECT_TRUE(found);
}
