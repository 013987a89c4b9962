// Bundled templates load and validate with the expected anatomy; broken files give one-line
// errors naming the file and the widget.
#include "core/base/input_error.h"
#include "core/base/names.h"
#include "core/widgets/widget_template.h"
#include "support/test_support.h"

#include <algorithm>
#include <cstdlib>
#include <regex>

namespace {

int count_matching(const rs::WidgetTemplate& t, const std::string& pattern) {
    const std::regex re(pattern);
    int n = 0;
    for (const rs::WidgetDef& w : t.widgets) n += std::regex_match(w.name, re) ? 1 : 0;
    return n;
}

// A small valid character: root, hips, two mirrored legs of knee and ankle.
const std::string kMini = R"({"name": "mini", "kind": "character", "widgets": [
  {"name": "C_root_wdg", "module": "C_root", "position": [0, 0, 0]},
  {"name": "C_hips_wdg", "parent": "C_root_wdg", "module": "C_spine", "position": [0, 0.5, 0]},
  {"name": "L_knee_wdg", "parent": "C_hips_wdg", "module": "L_leg", "mirror": "R_knee_wdg", "position": [0.1, 0.3, 0]},
  {"name": "R_knee_wdg", "parent": "C_hips_wdg", "module": "R_leg", "mirror": "L_knee_wdg", "position": [-0.1, 0.3, 0]},
  {"name": "L_ankle_wdg", "parent": "L_knee_wdg", "module": "L_leg", "mirror": "R_ankle_wdg", "position": [0.1, 0.05, 0]},
  {"name": "R_ankle_wdg", "parent": "R_knee_wdg", "module": "R_leg", "mirror": "L_ankle_wdg", "position": [-0.1, 0.05, 0]}
]})";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

// Writes `json` to a temporary file and returns the load error ("" if it loaded).
std::string load_error(const std::string& file_name, const std::string& json, std::string* path_out = nullptr) {
    const std::string path = rs::test::temp_dir() + "/" + file_name;
    rs::test::write_file(path, json);
    if (path_out) *path_out = path;
    try {
        rs::load_template(path);
    } catch (const rs::InputError& e) {
        return e.what();
    }
    return "";
}

void expect_error(const std::string& file_name, const std::string& json, const std::vector<std::string>& mentions) {
    std::string path;
    const std::string error = load_error(file_name, json, &path);
    ASSERT_FALSE(error.empty()) << file_name << " loaded but should not";
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;  // "FILE: problem"
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    for (const std::string& m : mentions) EXPECT_NE(error.find(m), std::string::npos) << "'" << m << "' not in: " << error;
}

}  // namespace

TEST(WidgetTemplate, EveryBundledTemplateLoadsAndValidates) {
    const std::vector<std::string> names = rs::list_templates();
    for (const char* expected : {"biped", "quadruped", "arm", "leg", "hand", "finger", "spine", "neckHead", "tail",
                                 "frontLeg", "hindLeg"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
    for (const std::string& name : names) {
        SCOPED_TRACE(name);
        rs::WidgetTemplate t;
        ASSERT_NO_THROW(t = rs::load_template(rs::template_path(name)));
        EXPECT_EQ(t.name, name);
        EXPECT_TRUE(t.kind == "character" || t.kind == "part");
        EXPECT_FALSE(t.description.empty());
        // Parents first, as the struct promises.
        for (size_t i = 0; i < t.widgets.size(); ++i)
            if (!t.widgets[i].parent.empty()) {
                EXPECT_LT(t.find(t.widgets[i].parent), static_cast<int>(i));
            }
        if (t.kind == "part") {
            EXPECT_EQ(count_matching(t, "R_.*"), 0);
            EXPECT_FALSE(t.attach.empty());
        }
    }
}

// Every bundled template names each of its modules' types in its "modules" map: nothing is
// left to the name-based fallback.
TEST(WidgetTemplate, BundledTemplatesNameEveryModuleType) {
    for (const std::string& name : rs::list_templates()) {
        SCOPED_TRACE(name);
        const std::string text = rs::test::read_file(rs::template_path(name));
        const rs::WidgetTemplate t = rs::load_template(rs::template_path(name));
        for (const rs::WidgetDef& w : t.widgets) {
            EXPECT_NE(text.find("\"" + w.module + "\": \"" + w.type + "\""), std::string::npos) << w.module << " has no explicit type";
            EXPECT_FALSE(w.type.empty());
        }
    }
    const rs::WidgetTemplate quad = rs::load_template(rs::template_path("quadruped"));
    ASSERT_GE(quad.find("R_scapula_wdg"), 0);
    ASSERT_GE(quad.find("C_tail1_wdg"), 0);
    EXPECT_EQ(quad.widgets[quad.find("R_scapula_wdg")].type, "frontLeg");
    EXPECT_EQ(quad.widgets[quad.find("C_tail1_wdg")].type, "tail");
}

// The map's type wins over the module's name; a module left out falls back to its last word;
// an entry for a module nobody uses is an error naming it.
TEST(WidgetTemplate, ModulesMapNamesTypes) {
    const std::string typed = replaced(kMini, R"("widgets": [)", R"("modules": {"L_leg": "hindLeg", "R_leg": "hindLeg"}, "widgets": [)");
    const rs::WidgetTemplate t = rs::parse_template(typed, "typed.json");
    EXPECT_EQ(t.widgets[t.find("L_knee_wdg")].type, "hindLeg");
    EXPECT_EQ(t.widgets[t.find("R_ankle_wdg")].type, "hindLeg");
    EXPECT_EQ(t.widgets[t.find("C_hips_wdg")].type, "spine");
    expect_error("stray_module.json", replaced(kMini, R"("widgets": [)", R"("modules": {"L_arm": "arm"}, "widgets": [)"),
                 {"'L_arm'", "no widget"});
    expect_error("bad_type.json", replaced(kMini, R"("widgets": [)", R"("modules": {"L_leg": 3}, "widgets": [)"), {"'L_leg'", "type"});
    expect_error("mirror_type.json", replaced(kMini, R"("widgets": [)", R"("modules": {"L_leg": "hindLeg"}, "widgets": [)"),
                 {"'L_knee_wdg'", "module types", "hindLeg"});
}

TEST(WidgetTemplate, PartListIsThePartTemplates) {
    const std::vector<std::string> parts = rs::list_part_templates();
    for (const char* expected : {"arm", "leg", "hand", "finger", "spine", "neckHead", "tail", "frontLeg", "hindLeg"})
        EXPECT_NE(std::find(parts.begin(), parts.end(), expected), parts.end()) << expected;
    EXPECT_EQ(std::find(parts.begin(), parts.end(), "biped"), parts.end());
    EXPECT_EQ(std::find(parts.begin(), parts.end(), "quadruped"), parts.end());
}

TEST(WidgetTemplate, BipedHasTheDefinedAnatomy) {
    const rs::WidgetTemplate t = rs::load_template(rs::template_path("biped"));
    EXPECT_EQ(t.kind, "character");
    EXPECT_EQ(t.widgets.size(), 76u);  // 12 centre + 2 x (4 arm + 20 hand + 8 leg)
    EXPECT_EQ(count_matching(t, "C_.*"), 12);
    for (const char* side : {"L", "R"}) {
        const std::string s = side;
        EXPECT_EQ(count_matching(t, s + "_(thumb|index|middle|ring|pinky)(1|2|3|Tip)_wdg"), 20) << side;
        EXPECT_EQ(count_matching(t, s + "_(heel|bankIn|bankOut)_wdg"), 3) << side;
    }
    EXPECT_GE(count_matching(t, "C_spine[0-9]+_wdg"), 3);
    EXPECT_GE(count_matching(t, "C_neck[0-9]+_wdg"), 2);
    int pivots = 0;
    for (const rs::WidgetDef& w : t.widgets) pivots += w.pivot_only ? 1 : 0;
    EXPECT_EQ(pivots, 6);
    // The anatomy table: head at 0.89 H, wrist in T-pose at 0.42 H out.
    EXPECT_FLOAT_EQ(t.widgets[t.find("C_head_wdg")].relative.y, 0.89f);
    EXPECT_EQ(t.widgets[t.find("L_wrist_wdg")].relative, glm::vec3(0.42f, 0.81f, 0.0f));
    EXPECT_EQ(t.widgets[t.find("L_elbow_wdg")].module, "L_arm");
    EXPECT_EQ(t.widgets[t.find("L_index1_wdg")].parent, "L_wrist_wdg");
    EXPECT_EQ(t.widgets[t.find("L_index1_wdg")].module, "L_hand");
    EXPECT_EQ(t.widgets[t.find("L_heel_wdg")].module, "L_leg");
    EXPECT_EQ(t.widgets[t.find("C_jaw_wdg")].module, "C_neck");
}

TEST(WidgetTemplate, QuadrupedHasTheDefinedAnatomy) {
    const rs::WidgetTemplate t = rs::load_template(rs::template_path("quadruped"));
    EXPECT_EQ(t.widgets.size(), 61u);  // 21 centre + 2 x (3 ear + 9 front leg + 8 hind leg)
    EXPECT_EQ(t.measure_x, rs::Measure::Width);
    EXPECT_EQ(t.measure_y, rs::Measure::Height);
    EXPECT_EQ(t.measure_z, rs::Measure::Length);
    EXPECT_GE(count_matching(t, "C_spine[0-9]+_wdg"), 4);
    EXPECT_GE(count_matching(t, "C_neck[0-9]+_wdg"), 3);
    EXPECT_GE(count_matching(t, "C_tail[0-9]+_wdg"), 5);
    EXPECT_EQ(count_matching(t, "C_tailTip_wdg"), 1);
    EXPECT_EQ(count_matching(t, "L_front(Paw|Toe|Heel|BankIn|BankOut)_wdg"), 5);
    EXPECT_EQ(count_matching(t, "L_hind(Paw|Toe|Heel|BankIn|BankOut)_wdg"), 5);
    EXPECT_EQ(t.widgets[t.find("L_hock_wdg")].module, "L_hindLeg");
    EXPECT_TRUE(t.widgets[t.find("R_frontHeel_wdg")].pivot_only);
    // Tail goes back and up from the pelvis.
    const glm::vec3 tail1 = t.widgets[t.find("C_tail1_wdg")].relative, tip = t.widgets[t.find("C_tailTip_wdg")].relative;
    EXPECT_LT(tip.z, tail1.z);
    EXPECT_GT(tip.y, tail1.y);
}

TEST(WidgetTemplate, MiniTemplateIsValidAndOrderedParentsFirst) {
    EXPECT_EQ(load_error("mini.json", kMini), "");
    // Listed child-first in the file: still loads, returned parents-first.
    const std::string shuffled = R"({"name": "s", "kind": "character", "widgets": [
      {"name": "C_hips_wdg", "parent": "C_root_wdg", "module": "C_spine", "position": [0, 0.5, 0]},
      {"name": "C_root_wdg", "module": "C_root", "position": [0, 0, 0]}]})";
    const rs::WidgetTemplate t = rs::parse_template(shuffled, "s.json");
    ASSERT_EQ(t.widgets.size(), 2u);
    EXPECT_EQ(t.widgets[0].name, "C_root_wdg");
    EXPECT_EQ(t.widgets[1].name, "C_hips_wdg");
}

TEST(WidgetTemplate, MissingParentNamesFileAndWidget) {
    expect_error("missing_parent.json", replaced(kMini, R"("parent": "L_knee_wdg")", R"("parent": "L_kne_wdg")"),
                 {"'L_ankle_wdg'", "'L_kne_wdg'", "does not exist"});
}

TEST(WidgetTemplate, DuplicateNameNamesFileAndWidget) {
    expect_error("duplicate.json",
                 replaced(kMini, R"({"name": "L_knee_wdg")",
                          R"({"name": "C_hips_wdg", "parent": "C_root_wdg", "module": "C_spine", "position": [0, 0.4, 0]},
                             {"name": "L_knee_wdg")"),
                 {"'C_hips_wdg'", "twice"});
}

TEST(WidgetTemplate, MirrorNotMutualNamesFileAndWidget) {
    expect_error("not_mutual.json",
                 replaced(kMini, R"("module": "R_leg", "mirror": "L_ankle_wdg")", R"("module": "R_leg", "mirror": "L_knee_wdg")"),
                 {"'L_ankle_wdg'", "'R_ankle_wdg'", "each other"});
}

TEST(WidgetTemplate, MirroredPositionMismatchNamesFileAndWidget) {
    expect_error("position_mismatch.json", replaced(kMini, "[-0.1, 0.05, 0]", "[-0.1, 0.06, 0]"),
                 {"'L_ankle_wdg'", "'R_ankle_wdg'", "mirror-image positions"});
}

TEST(WidgetTemplate, BadJsonNamesFile) {
    expect_error("bad.json", kMini.substr(0, kMini.size() - 3), {"not valid JSON"});
    expect_error("empty.json", "", {"not valid JSON"});
}

TEST(WidgetTemplate, CycleNamesFileAndWidget) {
    // knee <- ankle <- knee: both sides, so the mirror checks would pass; the cycle is the problem.
    std::string cyc = replaced(kMini, R"("name": "L_knee_wdg", "parent": "C_hips_wdg")", R"("name": "L_knee_wdg", "parent": "L_ankle_wdg")");
    cyc = replaced(cyc, R"("name": "R_knee_wdg", "parent": "C_hips_wdg")", R"("name": "R_knee_wdg", "parent": "R_ankle_wdg")");
    expect_error("cycle.json", cyc, {"cycle", "L_knee_wdg -> L_ankle_wdg -> L_knee_wdg"});
}

TEST(WidgetTemplate, OtherRuleBreaksAreReported) {
    expect_error("side.json", replaced(kMini, R"("name": "L_knee_wdg",)", R"("name": "L_knee_wdg", "side": "R",)"),
                 {"'L_knee_wdg'", "side R"});
    expect_error("two_roots.json", replaced(kMini, R"("parent": "C_root_wdg")", R"("parent": "")"),
                 {"'C_hips_wdg'", "second root"});
    expect_error("typo_key.json", replaced(kMini, R"("name": "L_knee_wdg", "parent")", R"("name": "L_knee_wdg", "parnet")"),
                 {"'L_knee_wdg'", "unknown key 'parnet'"});
    expect_error("bad_name.json", replaced(kMini, "\"C_hips_wdg\", \"parent\"", "\"hips\", \"parent\""),
                 {"'hips'", "naming scheme"});
    expect_error("off_centre.json", replaced(kMini, "[0, 0.5, 0]", "[0.01, 0.5, 0]"), {"'C_hips_wdg'", "centre line"});
    expect_error("on_parent.json", replaced(replaced(kMini, "[0.1, 0.05, 0]", "[0.1, 0.3, 0]"), "[-0.1, 0.05, 0]", "[-0.1, 0.3, 0]"),
                 {"'L_ankle_wdg'", "sits on its parent 'L_knee_wdg'"});
    expect_error("no_mirror.json", replaced(kMini, R"(, "mirror": "R_knee_wdg")", ""), {"'L_knee_wdg'", "no mirror"});
    expect_error("bad_position.json", replaced(kMini, "[0.1, 0.3, 0]", "[0.1, 0.3]"), {"'L_knee_wdg'", "three numbers"});
    expect_error("huge.json", replaced(kMini, "[0.1, 0.3, 0]", "[1e999, 0.3, 0]"), {"1e999"});
    expect_error("module.json", replaced(kMini, R"("module": "R_leg", "mirror": "L_knee_wdg")", R"("module": "L_leg", "mirror": "L_knee_wdg")"),
                 {"'R_knee_wdg'", "module 'L_leg'"});
    const std::string part = R"({"name": "p", "kind": "part", "widgets": [
      {"name": "L_a_wdg", "module": "L_arm", "position": [0.1, 0, 0]},
      {"name": "R_a_wdg", "module": "R_arm", "position": [-0.1, 0, 0]}]})";
    expect_error("part_right.json", part, {"'R_a_wdg'", "right-side"});
    const std::string missing = rs::test::temp_dir() + "/nope.json";
    try {
        rs::load_template(missing);
        ADD_FAILURE() << "a missing file loaded";
    } catch (const rs::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
    }
}

TEST(WidgetTemplate, TemplateDirFollowsEnvironment) {
    const char* old = std::getenv("RIGSTUDIO_ASSETS");
    const std::string saved = old ? old : "";
    unsetenv("RIGSTUDIO_ASSETS");
    EXPECT_EQ(rs::template_dir(), std::string(RIGSTUDIO_ASSET_DIR) + "/templates");
    setenv("RIGSTUDIO_ASSETS", "/elsewhere", 1);
    EXPECT_EQ(rs::template_dir(), "/elsewhere/templates");
    EXPECT_EQ(rs::template_path("biped"), "/elsewhere/templates/biped.json");
    if (old)
        setenv("RIGSTUDIO_ASSETS", saved.c_str(), 1);
    else
        unsetenv("RIGSTUDIO_ASSETS");
}
