// Keys from the pose library and the channel box (real X input from xdotool under Xvfb, issue
// #15): the left foot raised 0.1 and saved as a pose, every control reset, the ruler clicked on
// frame 24, the pose's "As key": the foot is up again and keyed on 24 alone. Then the
// channel box's "Switch + key" switches the leg to FK keyed: the saved project's switch
// attribute has stepped keys on 23 (IK) and 24 (FK).
#include "core/project/project.h"
#include "core/project/scene.h"
#include "support/gui_session.h"
#include "support/test_support.h"

#include <filesystem>

using namespace rs;
namespace fs = std::filesystem;

TEST(GuiPoseKeys, ApplyAsKeyThenSwitchAndKeyTheLeg) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "GUI tests run under Xvfb (scripts/test.sh starts it)";
    const std::string dir = test::temp_dir();
    const std::string mesh = test::sample_copy("biped", dir + "/hero.glb");
    test::GuiSession s(mesh, dir);
    ASSERT_TRUE(s.start()) << "the app never said it was ready";
    ASSERT_TRUE(s.build_rig());
    ASSERT_TRUE(s.pick("L_legIk_ctrl"));
    ASSERT_TRUE(s.click_hook("field:TranslateY", "ctrl"));
    test::xdotool("type --delay 50 0.1");
    s.app.wait_frames();
    s.press("Return");
    ASSERT_TRUE(s.click_hook("button:SavePose"));
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved pose 'pose' to the library").has_value());
    s.move({640.0f, 60.0f});
    s.press("shift+r");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Reset every control to rest").has_value());
    EXPECT_NEAR(s.hook("anim")[2], 0.0f, 1e-6f);

    const std::vector<float> ruler = s.hook("timeline");
    ASSERT_EQ(ruler.size(), 3u);
    s.click({ruler[2], ruler[1]});
    ASSERT_NEAR(s.hook("anim")[0], 24.0f, 1e-3f);
    ASSERT_TRUE(s.click_hook("pose-key:pose")) << "no As key in the pose library";
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Applied pose 'pose' as keys on 1 control(s) at frame 24").has_value());
    EXPECT_NEAR(s.hook("anim")[2], 0.1f, 1e-5f);
    EXPECT_EQ(s.hook("keys"), (std::vector<float>{24.0f}));
    if (const char* keep = std::getenv("RIGSTUDIO_KEEP_SHOTS")) {  // to look at it: the key tick, the library's buttons
        s.press("F12");
        const auto shot = s.app.seen_or_wait("rigstudio: screenshot ");
        ASSERT_TRUE(shot.has_value());
        fs::copy_file(shot->substr(shot->find_last_of(' ') + 1), std::string(keep) + "/gui_pose_keys.png",
                      fs::copy_options::overwrite_existing);
    }

    ASSERT_TRUE(s.click_hook("button:SwitchKey")) << "no Switch + key in the channel box";
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: L_leg switched to FK (matched), keyed at frame 24").has_value());
    s.move({640.0f, 60.0f});
    s.press("ctrl+s");
    s.press("Return");
    ASSERT_TRUE(s.app.seen_or_wait("rigstudio: Saved " + dir + "/hero.rig.json").has_value());
    s.quit();

    const Project project = load_project(dir + "/hero.rig.json");
    ASSERT_EQ(project.clips.size(), 1u);
    const Clip& clip = project.clips[0];
    const ControlAnim& foot = clip.controls.at("L_legIk_ctrl");
    ASSERT_EQ(foot.channels[1].keys.size(), 1u);
    EXPECT_NEAR(foot.channels[1].keys[0].value, 0.1f, 1e-5f);
    const AnimCurve* ikfk = nullptr;
    for (const auto& [name, anim] : clip.controls)
        if (anim.attributes.count("ikFk") && name.rfind("L_leg", 0) == 0) ikfk = &anim.attributes.at("ikFk");
    ASSERT_NE(ikfk, nullptr) << "no ikFk keys on the left leg";
    ASSERT_EQ(ikfk->keys.size(), 2u);
    EXPECT_EQ(ikfk->keys[0].frame, 23.0f);
    EXPECT_EQ(ikfk->keys[0].value, 100.0f);
    EXPECT_EQ(ikfk->keys[1].frame, 24.0f);
    EXPECT_EQ(ikfk->keys[1].value, 0.0f);
    EXPECT_EQ(ikfk->keys[0].interp, Interpolation::Stepped);
}
