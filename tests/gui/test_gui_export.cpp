// A user exporting from the app (real X input under Xvfb): pose the left foot in the channel
// box, then File > Export (glTF, FBX)... > Export. The file validates clean with the Khronos
// validator, and its joints carry the pose: the left ankle is raised as in RigStudio. The same
// with the FBX format chosen in the window: an FBX whose joints, read back by Assimp, carry it.
#include "core/io/assimp_skin.h"
#include "core/io/gltf_load.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/gltf_validator.h"
#include "support/gui_session.h"
#include "support/test_support.h"

#include <algorithm>
#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

// The app started, the rig built (B), and the left foot up by 0.1 m, typed into the channel box.
void rig_and_lift_the_left_foot(test::GuiSession& ui) {
    ASSERT_TRUE(ui.start());
    ui.press("b");
    ASSERT_TRUE(ui.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value());
    ASSERT_TRUE(ui.click_hook("picker:L_legIk_ctrl"));
    ASSERT_TRUE(ui.app.seen_or_wait("rigstudio: selected L_legIk_ctrl").has_value());
    ASSERT_TRUE(ui.click_hook("field:TranslateY", "ctrl"));
    test::xdotool("type --delay 50 0.1");
    ui.app.wait_frames();
    ui.press("Return");
}

// The exported file's left ankle sits 0.1 m above the rest one (the foot's translate Y is up).
void expect_left_ankle_lifted(const GltfSkin& skin, const std::string& mesh) {
    const Rig rig = build_scene_rig(open_scene(mesh)).result.rig;
    const auto world = gltf_joint_world(skin, skin.nodes);
    const int ankle = int(std::find(skin.names.begin(), skin.names.end(), "L_ankle_jnt") - skin.names.begin());
    ASSERT_LT(ankle, int(skin.names.size()));
    const glm::vec3 rest = rig.skeleton.joints[rig.skeleton.find("L_ankle_jnt")].position();
    const glm::vec3 posed(world[ankle][3]);
    EXPECT_NEAR(posed.y - rest.y, 0.1f, 1e-4f);
    EXPECT_NEAR(posed.x, rest.x, 1e-4f);
}

}  // namespace

TEST(GuiExport, FileExportWritesAValidPosedCharacter) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir(), mesh = dir + "/hero.glb";
    test::GuiSession ui(test::sample_copy("biped", mesh), dir);
    ASSERT_NO_FATAL_FAILURE(rig_and_lift_the_left_foot(ui));
    test::AppProcess& app = ui.app;

    ASSERT_TRUE(ui.click_hook("menu:File"));
    ASSERT_TRUE(ui.click_hook("menu:ExportglTF")) << "no Export item in the File menu";
    ASSERT_TRUE(ui.click_hook("button:Export")) << "no export window";
    const auto done = app.seen_or_wait("rigstudio: exported ");
    ASSERT_TRUE(done.has_value());
    const std::string out = dir + "/hero_rigged.glb";
    EXPECT_EQ(done->rfind("rigstudio: exported " + out, 0), 0u) << *done;
    ui.quit();

    const test::ValidatorResult v = test::validate_gltf(out);
    ASSERT_TRUE(v.ran) << v.problem;
    EXPECT_EQ(v.errors, 0) << v.messages;
    EXPECT_EQ(v.warnings, 0) << v.messages;
    expect_left_ankle_lifted(read_gltf_skin(out), mesh);
}

TEST(GuiExport, ChoosingFbxInTheWindowWritesAPosedFbx) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir(), mesh = dir + "/hero.glb";
    test::GuiSession ui(test::sample_copy("biped", mesh), dir);
    ASSERT_NO_FATAL_FAILURE(rig_and_lift_the_left_foot(ui));
    test::AppProcess& app = ui.app;

    ASSERT_TRUE(ui.click_hook("menu:File"));
    ASSERT_TRUE(ui.click_hook("menu:ExportglTF")) << "no Export item in the File menu";
    ASSERT_TRUE(ui.click_hook("radio:FormatFbx")) << "no format choice in the export window";
    app.wait_frames();
    ui.press("F12");  // the window with FBX chosen and its plan
    const auto shot = app.seen_or_wait("rigstudio: screenshot ");
    ASSERT_TRUE(shot.has_value());
    if (const char* keep = std::getenv("RIGSTUDIO_KEEP_SHOTS")) {  // to look at it
        const std::string png = shot->substr(shot->find_last_of(' ') + 1);
        fs::copy_file(png, std::string(keep) + "/gui_export_fbx.png", fs::copy_options::overwrite_existing);
    }
    ASSERT_TRUE(ui.click_hook("button:Export"));
    const auto done = app.seen_or_wait("rigstudio: exported ");
    ASSERT_TRUE(done.has_value());
    const std::string out = dir + "/hero_rigged.fbx";
    EXPECT_EQ(done->rfind("rigstudio: exported " + out, 0), 0u) << *done;
    ui.quit();

    EXPECT_EQ(test::read_file(out).substr(0, 20), "Kaydara FBX Binary  ");
    const GltfSkin skin = read_assimp_skin(out);
    EXPECT_EQ(skin.names.size(), 59u);  // Assimp's bones are the weighted joints: all 60 but the root
    expect_left_ankle_lifted(skin, mesh);
}
