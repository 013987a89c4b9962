// The JSON readers' refusals: one line naming the file, the place and the key, never
// nlohmann's own words ("[json.exception.type_error.302] type must be string").
#include "core/base/input_error.h"
#include "core/base/json_util.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/skin/weights_files.h"
#include "core/widgets/widgets_file.h"
#include "support/test_support.h"

#include <functional>

using namespace rs;

namespace {

std::string refusal(const std::function<void()>& read) {
    try {
        read();
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        EXPECT_EQ(msg.find("json.exception"), std::string::npos) << msg;
        return msg;
    }
    ADD_FAILURE() << "no InputError";
    return "";
}

std::string written(const std::string& name, const std::string& text) {
    const std::string path = test::temp_dir() + "/" + name;
    test::write_file(path, text);
    return path;
}

}  // namespace

TEST(JsonLoad, TypedAccessorsNameThePlaceAndTheKey) {
    const json j = json::parse(R"({"name": 12, "flag": "yes", "n": 2.5, "list": {}, "deep": {"x": 1e300}})");
    const JsonPlace place{"f.json", "widget 12"};
    EXPECT_EQ(refusal([&] { json_string(j, "name", place); }), "f.json: widget 12: \"name\" must be a string, not a number");
    EXPECT_EQ(refusal([&] { json_string(j, "missing", place); }), "f.json: widget 12: \"missing\" is missing");
    EXPECT_EQ(refusal([&] { json_bool_or(j, "flag", true, place); }), "f.json: widget 12: \"flag\" must be true or false, not a string");
    EXPECT_EQ(refusal([&] { json_int_or(j, "n", 0, 0, 9, place); }), "f.json: widget 12: \"n\": must be an integer from 0 to 9");
    EXPECT_EQ(refusal([&] { json_array_member(j, "list", place); }), "f.json: widget 12: \"list\" must be an array, not an object");
    EXPECT_EQ(refusal([&] { json_number(j["deep"], "x", {"f.json", ""}); }), "f.json: \"x\": must be a finite number");
    EXPECT_EQ(json_string_or(j, "other", "fallback", place), "fallback");
    EXPECT_EQ(json_int_or(j, "other", 7, 0, 9, place), 7);
    EXPECT_DOUBLE_EQ(json_number(j, "n", place), 2.5);
}

TEST(JsonLoad, DeepNestingIsRefusedBeforeParsing) {
    EXPECT_EQ(json_nesting_depth(R"({"a": [1, {"b": "[[[[["}]})"), 3);  // brackets in strings do not count
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_EQ(refusal([&] { parse_json(deep, "deep.json"); }), "deep.json: JSON nested deeper than 64 levels");
    // nlohmann throws out_of_range, not parse_error, for a number past a double (fuzz case 15095).
    EXPECT_EQ(refusal([&] { parse_json("[1e340]", "n.json"); }).rfind("n.json: not valid JSON (number overflow parsing '1e340'", 0), 0u);
}

TEST(JsonLoad, ProjectWithANumberForANameNamesTheWidget) {
    const std::string path = written("p.rig.json", R"({"format":"rigstudio-project","version":1,"mesh":"m.glb",
        "widgets":[{"name":"C_hips_wdg","position":[0,1,0]},{"name":12,"position":[0,1,0]}]})");
    EXPECT_EQ(refusal([&] { load_project(path); }), path + ": widget 1: \"name\" must be a string, not a number");
    const std::string side = written("s.rig.json", R"({"format":"rigstudio-project","mesh":"m.glb","options":{"mirror":"on"},
        "widgets":[{"name":"C_hips_wdg","position":[0,1,0]}]})");
    EXPECT_EQ(refusal([&] { load_project(side); }), side + ": \"options\": \"mirror\" must be true or false, not a string");
    const std::string version = written("v.rig.json", R"({"format":"rigstudio-project","version":"1","widgets":[]})");
    EXPECT_EQ(refusal([&] { load_project(version); }), version + ": \"version\": must be an integer from 0 to 1073741824, not a string");
}

TEST(JsonLoad, WidgetsSkeletonAndWeightsFilesNameTheField) {
    Scene scene = open_scene(bundled_sample("biped"));
    WidgetSet set = scene.project.widgets;
    const std::string widgets = written("w.json", R"({"widgets":[{"name":"C_hips_wdg","position":[0,1,0]},{"name":null}]})");
    EXPECT_EQ(refusal([&] { apply_widgets_file(set, widgets); }), widgets + ": widget 1: \"name\" must be a string, not null");
    EXPECT_EQ(set.widgets[set.find("C_hips_wdg")].position, scene.project.widgets.widgets[set.find("C_hips_wdg")].position);

    const std::string skel = written("s.skel.json", R"({"joints":[{"name":"a","head":[0,0,0],"tail":[0,1,0],"deform":1}]})");
    EXPECT_EQ(refusal([&] { load_skeleton_bones(skel); }), skel + ": joint 'a': \"deform\" must be true or false, not a number");
    const std::string parent = written("p.skel.json", R"({"joints":[{"name":"a","head":[0,0,0],"tail":[0,1,0],"parent":3}]})");
    EXPECT_EQ(refusal([&] { load_skeleton_bones(parent); }), parent + ": joint 'a': \"parent\": must be an integer from -1 to 0");

    const std::string weights = written("w.weights.json", R"({"bones":["a","b"],"weights":[[[0,1.0]],[[1,"half"]]]})");
    EXPECT_EQ(refusal([&] { load_weights_by_name(weights); }), weights + ": vertex 1: weight: must be a number, not a string");
    const std::string bone = written("b.weights.json", R"({"bones":["a","b"],"weights":[[[2,1.0]]]})");
    EXPECT_EQ(refusal([&] { load_weights_by_name(bone); }), bone + ": vertex 0: bone index: must be an integer from 0 to 1");
    const std::string names = written("n.weights.json", R"({"bones":["a",7],"weights":[]})");
    EXPECT_EQ(refusal([&] { load_weights_by_name(names); }), names + ": bone 1: must be a string, not a number");
}
