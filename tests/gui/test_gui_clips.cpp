// Clips in the window (real X input from xdotool under Xvfb, issue #15). The timeline's clip
// combo holds the clip menu (ui/clip_panel.h): rename the first clip, duplicate it, a taken name
// refused with the reason shown, delete the copy and Ctrl+Z brings it back; the saved project
// has the clips and keys. File > Export lists the clips with tick boxes: with one of two
// unticked, the .glb holds exactly the other animation, by name, and validates clean.
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/gltf_validator.h"
#include "support/gui_session.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <tiny_gltf.h>

#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

namespace {

// The clip combo open, the name field given `name`, then a click on the menu's `button`.
void clip_menu(test::GuiSession& s, const std::string& name, const std::string& button) {
    ASSERT_TRUE(s.click_hook("field:ClipName")) << "no clip menu";
    test::xdotool("type --delay 50 '" + name + "'");
    s.app.wait_frames();
    ASSERT_TRUE(s.click_hook(button)) << button;
}

// True once `n` lines starting with `prefix` have been read (a message that repeats).
bool seen_times(test::AppProcess& app, const std::string& prefix, size_t n) {
    for (int i = 0; i < 300; ++i) {
        size_t count = 0;
        for (const std::string& line : app.lines()) count += line.rfind(prefix, 0) == 0;
        if (count >= n) return true;
        app.next_line(0.1);
    }
    return false;
}

// Keys the left foot with S (the viewport has the keyboard while the mouse is over it): the
// `n`th "Keyed 1 control(s) at frame 1".
void key_foot(test::GuiSession& s, size_t n) {
    s.move({640.0f, 60.0f});
    s.press("s");
    ASSERT_TRUE(seen_times(s.app, "rigstudio: Keyed 1 control(s) at frame 1", n)) << "key " << n;
}

}  // namespace

TEST(GuiClips, RenameDuplicateRefuseDeleteAndUndoInTheClipMenu) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    ASSERT_TRUE(s.build_rig());
    ASSERT_TRUE(s.pick("L_legIk_ctrl"));
    key_foot(s, 1);  // makes the clip "clip"

    ASSERT_TRUE(s.click_hook("combo:Clip")) << "no clip combo on the timeline";
    clip_menu(s, "walk", "button:RenameClip");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Renamed the clip 'clip' to 'walk'").has_value());
    ASSERT_TRUE(s.click_hook("button:DuplicateClip"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Duplicated the clip 'walk' as 'walk copy'").has_value());
    // The copy is current; renaming it "walk" is refused, and the menu says why.
    clip_menu(s, "walk", "button:RenameClip");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Clip name: there is already a clip named 'walk'").has_value());
    s.press("F12");
    const auto shot = s.app.seen_or_wait("rigstudio: screenshot ");
    ASSERT_TRUE(shot.has_value());
    const std::string png_path = shot->substr(std::string("rigstudio: screenshot ").size());
    if (const char* keep = std::getenv("RIGSTUDIO_KEEP_SHOTS"))  // to look at it
        fs::copy_file(png_path, std::string(keep) + "/gui_clip_menu.png", fs::copy_options::overwrite_existing);
    // The refusal is drawn in red under the field.
    const test::PngImage png = test::load_png(png_path);
    const std::vector<float> field = s.hook("field:ClipName");
    ASSERT_EQ(field.size(), 2u);
    int red = 0;
    for (int y = int(field[1]) + 30; y < int(field[1]) + 70; ++y)
        for (int x = int(field[0]) - 90; x < int(field[0]) + 150; ++x) {
            const glm::ivec3 c = png.at(x, y);
            red += c.r > 200 && c.g < 150 && c.b < 150;
        }
    EXPECT_GT(red, 30) << "no refusal shown under the name field";

    ASSERT_TRUE(s.click_hook("button:DeleteClip"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Removed the clip 'walk copy'").has_value());
    s.click({640.0f, 790.0f});  // on the status bar: closes the combo
    s.move({640.0f, 60.0f});
    s.press("ctrl+z");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Undo (keys)").has_value());
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + dir + "/hero.rig.json").has_value());
    s.quit();

    const Project project = load_project(dir + "/hero.rig.json");
    ASSERT_EQ(project.clips.size(), 2u);
    EXPECT_EQ(project.clips[0].name, "walk");
    EXPECT_EQ(project.clips[1].name, "walk copy");
    for (const Clip& c : project.clips) {
        ASSERT_EQ(c.controls.count("L_legIk_ctrl"), 1u) << c.name;
        EXPECT_EQ(keyed_frames(c), (std::vector<float>{1.0f})) << c.name;
    }
}

TEST(GuiClips, ExportWritesOnlyTheTickedClips) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    s.press("b");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Skin weights ready", 120.0).has_value());
    ASSERT_TRUE(s.pick("L_legIk_ctrl"));
    key_foot(s, 1);  // the clip "clip"
    ASSERT_TRUE(s.click_hook("combo:Clip"));
    clip_menu(s, "idle", "button:NewClip");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Added the clip 'idle'").has_value());
    s.click({640.0f, 790.0f});  // closes the combo
    key_foot(s, 2);  // the clip "idle"

    ASSERT_TRUE(s.click_hook("menu:File"));
    ASSERT_TRUE(s.click_hook("menu:ExportglTF"));
    ASSERT_TRUE(s.click_hook("check:Clip:clip")) << "no tick box for the clip 'clip'";
    s.app.wait_frames();
    s.press("F12");
    const auto shot = s.app.seen_or_wait("rigstudio: screenshot ");
    ASSERT_TRUE(shot.has_value());
    if (const char* keep = std::getenv("RIGSTUDIO_KEEP_SHOTS"))
        fs::copy_file(shot->substr(shot->find_last_of(' ') + 1), std::string(keep) + "/gui_export_clips.png",
                      fs::copy_options::overwrite_existing);
    ASSERT_TRUE(s.click_hook("button:Export"));
    const auto done = s.app.seen_or_wait("rigstudio: exported ");
    ASSERT_TRUE(done.has_value());
    const std::string out = dir + "/hero_rigged.glb";
    EXPECT_EQ(done->rfind("rigstudio: exported " + out, 0), 0u) << *done;
    s.quit();

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; },
                          nullptr);
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, out)) << err;
    const test::ValidatorResult v = test::validate_gltf(out);
    ASSERT_TRUE(v.ran) << v.problem;
    EXPECT_EQ(v.errors, 0) << v.messages;
    EXPECT_EQ(v.warnings, 0) << v.messages;
    ASSERT_EQ(model.animations.size(), 1u);
    EXPECT_EQ(model.animations[0].name, "idle");
    EXPECT_GT(model.animations[0].channels.size(), 0u);
}
