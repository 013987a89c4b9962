// Animation on the command line: `rigstudio key` sets keys from pose files and the project
// reopens with them (the foot halfway up at the middle frame), grows an existing clip, refuses
// bad input without writing; `rigstudio export --clips` carries the clips (held joints as two
// keys, every frame with --bake-all); `rigstudio render
// --clip` draws two frames that differ where the keyed foot moved and nowhere on the other
// side, and `--frames A:B` writes one picture per frame.
#include "core/anim/sample_clip.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "render/camera.h"
#include "support/png_image.h"
#include "support/test_support.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <filesystem>

using namespace rs;

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string biped_project(const std::string& dir) {
    const auto r = test::run_rigstudio("build " + quoted(bundled_sample("biped")) + " --save " + quoted(dir + "/b.rig.json"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir + "/b.rig.json";
}

constexpr const char* kFootRest = R"({"controls": {"L_legIk_ctrl": {}}})";
constexpr const char* kFootUp = R"({"controls": {"L_legIk_ctrl": {"translate": [0, 0.2, 0.1], "attributes": {"footRoll": 20}}}})";

// The left ankle's height over rest at a frame of the project's clip.
float ankle_rise(const std::string& project, const std::string& clip_name, float frame) {
    const Scene scene = open_scene(project);
    const Rig rig = build_scene_rig(scene).result.rig;
    const Clip* clip = nullptr;
    for (const Clip& c : scene.project.clips)
        if (c.name == clip_name) clip = &c;
    EXPECT_NE(clip, nullptr) << clip_name;
    if (!clip) return NAN;
    RigState rest, posed;
    rest.resize(rig), posed.resize(rig);
    evaluate(rig, rest_pose(rig), rest);
    evaluate(rig, sample_clip(rig, *clip, frame, rest_pose(rig)), posed);
    const int ankle = rig.skeleton.find("L_ankle_jnt");
    return joint_world(rig, posed, ankle)[3].y - joint_world(rig, rest, ankle)[3].y;
}

}  // namespace

TEST(CliKey, PoseFilesBecomeKeysAndTheProjectReopensWithThem) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/rest.json", kFootRest);
    test::write_file(dir + "/up.json", kFootUp);
    const auto r = test::run_rigstudio("key " + quoted(project) + " --clip walk --frame 1 --pose " + quoted(dir + "/rest.json") +
                                       " --frame 25 --pose " + quoted(dir + "/up.json") + " --interpolation linear --out " +
                                       quoted(dir + "/k.rig.json"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("clip 'walk' (24 fps, frames 1 to 25, linear)"), std::string::npos) << r.out;
    const Project p = load_project(dir + "/k.rig.json");
    ASSERT_EQ(p.clips.size(), 1u);
    const Clip& walk = p.clips[0];
    EXPECT_EQ(walk.fps, 24);
    EXPECT_EQ(walk.start, 1);
    EXPECT_EQ(walk.end, 25);
    ASSERT_EQ(walk.controls.size(), 1u);  // only the pose files' control
    const ControlAnim& foot = walk.controls.at("L_legIk_ctrl");
    ASSERT_EQ(foot.channels[1].keys.size(), 2u);
    EXPECT_EQ(foot.channels[1].keys[1].value, 0.2f);
    EXPECT_EQ(foot.channels[1].keys[0].interp, Interpolation::Linear);
    EXPECT_EQ(foot.attributes.at("footRoll").keys[1].value, 20.0f);
    // Halfway in time, the linear keys put the foot control halfway up; IK carries the ankle.
    const float full = ankle_rise(dir + "/k.rig.json", "walk", 25.0f), half = ankle_rise(dir + "/k.rig.json", "walk", 13.0f);
    EXPECT_GT(full, 0.15f);
    EXPECT_NEAR(half, 0.5f * (full - ankle_rise(dir + "/k.rig.json", "walk", 1.0f)), 0.01f);

    // Keying again at 30 fps on frame 48: the clip grows, the earlier keys stay.
    const auto again = test::run_rigstudio("key " + quoted(dir + "/k.rig.json") + " --clip walk --fps 30 --frame 48 --pose " +
                                           quoted(dir + "/rest.json") + " --out " + quoted(dir + "/k2.rig.json"));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    const Project p2 = load_project(dir + "/k2.rig.json");
    EXPECT_EQ(p2.clips[0].fps, 30);
    EXPECT_EQ(p2.clips[0].end, 48);
    EXPECT_EQ(p2.clips[0].controls.at("L_legIk_ctrl").channels[1].keys.size(), 3u);
    EXPECT_EQ(p2.clips[0].controls.at("L_legIk_ctrl").channels[1].keys[2].interp, Interpolation::Smooth);

    // The export carries it as an animation; a clip the project lacks is one line naming it.
    const auto exported = test::run_rigstudio("export " + quoted(dir + "/k.rig.json") + " --clips all --out " + quoted(dir + "/k.glb"));
    ASSERT_EQ(exported.exit_code, 0) << exported.err;
    EXPECT_NE(exported.out.find("1 clip baked as animations"), std::string::npos) << exported.out;
    // The joints no key moves keep two held keys; --bake-all gives every channel its 25 frames.
    const auto baked = test::run_rigstudio("export " + quoted(dir + "/k.rig.json") + " --clips all --bake-all --out " + quoted(dir + "/kb.glb"));
    ASSERT_EQ(baked.exit_code, 0) << baked.err;
    const auto sampler_keys = [](const std::string& file) {
        tinygltf::TinyGLTF loader;
        tinygltf::Model m;
        std::string err, warn;
        EXPECT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, file)) << err;
        std::vector<size_t> keys;
        for (const tinygltf::AnimationSampler& s : m.animations.at(0).samplers) keys.push_back(m.accessors[s.input].count);
        return keys;
    };
    const std::vector<size_t> kept = sampler_keys(dir + "/k.glb"), all = sampler_keys(dir + "/kb.glb");
    ASSERT_EQ(kept.size(), all.size());
    EXPECT_EQ(std::count(all.begin(), all.end(), size_t(25)), std::ptrdiff_t(all.size()));
    EXPECT_GT(std::count(kept.begin(), kept.end(), size_t(2)), 0) << "no channel kept as keys";
    const auto missing = test::run_rigstudio("export " + quoted(dir + "/k.rig.json") + " --clips walk,run --out " + quoted(dir + "/m.glb"));
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("m.glb: the project has no clip 'run'"), std::string::npos) << missing.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/m.glb"));
}

TEST(CliKey, BadInputExitsWithOneLineAndWritesNothing) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/bad.json", R"({"controls": {"L_nothing_ctrl": {}}})");
    test::write_file(dir + "/up.json", kFootUp);
    const auto r = test::run_rigstudio("key " + quoted(project) + " --clip walk --frame 1 --pose " + quoted(dir + "/bad.json") +
                                       " --out " + quoted(dir + "/o.rig.json"));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("bad.json: the rig has no control 'L_nothing_ctrl'"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/o.rig.json"));
    const std::string up = quoted(dir + "/up.json"), out = " --out " + quoted(dir + "/o.rig.json");
    EXPECT_EQ(test::run_rigstudio("key " + quoted(project) + " --clip walk --frame 1 --pose " + up + " --interpolation bezier" + out).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("key " + quoted(project) + " --clip walk --frame 1.5 --pose " + up + out).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("key " + quoted(project) + " --clip walk --fps 25 --frame 1 --pose " + up + out).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("key " + quoted(project) + " --clip walk --pose " + up + out).exit_code, 2);
    EXPECT_EQ(test::run_rigstudio("key " + quoted(project) + " --frame 1 --pose " + up + out).exit_code, 2);
    EXPECT_FALSE(std::filesystem::exists(dir + "/o.rig.json"));
}

TEST(CliRender, TwoFramesOfAClipDifferWhereTheFootMovedOnly) {
    const std::string dir = test::temp_dir();
    const std::string project = biped_project(dir);
    test::write_file(dir + "/rest.json", kFootRest);
    test::write_file(dir + "/up.json", R"({"controls": {"L_legIk_ctrl": {"translate": [0, 0.25, 0]}}})");
    ASSERT_EQ(test::run_rigstudio("key " + quoted(project) + " --clip step --frame 1 --pose " + quoted(dir + "/rest.json") +
                                  " --frame 24 --pose " + quoted(dir + "/up.json") + " --out " + quoted(dir + "/k.rig.json"))
                  .exit_code,
              0);
    const int w = 400, h = 600;
    for (const char* f : {"1", "24"}) {
        const auto r = test::run_rigstudio("render " + quoted(dir + "/k.rig.json") + " --clip step --frame " + f +
                                           " --view front --no-xray --size 400x600 --out " + quoted(dir + "/f" + f + ".png"));
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const test::PngImage a = test::load_png(dir + "/f1.png"), b = test::load_png(dir + "/f24.png");
    ASSERT_EQ(a.w, w);
    ASSERT_EQ(b.h, h);
    // Where the left foot is on screen (the front view shows the character's left on the right).
    const Scene scene = open_scene(dir + "/k.rig.json");
    const Rig rig = build_scene_rig(scene).result.rig;
    Camera camera;
    camera.set_view(View::Front);
    camera.frame(scene.bounds);
    const glm::vec3 ankle = rig.skeleton.joints[rig.skeleton.find("L_ankle_jnt")].rest[3];
    const glm::vec3 on_screen = camera.project(ankle, w, h);
    int changed_near = 0, changed_other_side = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::ivec3 d = glm::abs(a.at(x, y) - b.at(x, y));
            if (d.x + d.y + d.z < 30) continue;
            // Beyond the mirror plane (the image's middle column) from the left foot: the right leg
            // (the crotch, where the left thigh's inner side meets the plane, 5% of the width, aside).
            const bool other_side = (float(x) - w / 2.0f) * (on_screen.x - w / 2.0f) < 0.0f && std::abs(x - w / 2) > w / 20;
            if (other_side) ++changed_other_side;
            else if (std::abs(x - on_screen.x) < 0.15f * w) ++changed_near;
        }
    EXPECT_GT(changed_near, 500) << "pixels changed around the left foot (at " << on_screen.x << ", " << on_screen.y << ")";
    EXPECT_LT(changed_other_side, 20) << "pixels changed on the right side";

    // --frames writes one picture per frame.
    const auto frames = test::run_rigstudio("render " + quoted(dir + "/k.rig.json") + " --clip step --frames 1:3 --size 160x120 --out " +
                                            quoted(dir + "/frames"));
    ASSERT_EQ(frames.exit_code, 0) << frames.err;
    for (const char* name : {"frame_0001.png", "frame_0002.png", "frame_0003.png"})
        EXPECT_EQ(test::load_png(dir + "/frames/" + name).w, 160) << name;
    EXPECT_FALSE(std::filesystem::exists(dir + "/frames/frame_0004.png"));
    const auto bad = test::run_rigstudio("render " + quoted(dir + "/k.rig.json") + " --clip run --frame 1 --out " + quoted(dir + "/x.png"));
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.err.find("k.rig.json: the project has no clip 'run'"), std::string::npos) << bad.err;
}
