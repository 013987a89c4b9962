// FBX export checked with a real client: Blender's own FBX importer (tools/blender/fbx_check.py,
// headless) reads `rigstudio export ... --out OUT.fbx` and must see one armature with every
// exported joint, every vertex weighted, and the skinned positions of the pose equal to
// RigStudio's own skinning within 1e-4 of the character's height: on both bundled samples
// posed, on a project's saved poses as takes, on a keyed clip played frame by frame (as an FBX
// take and, through Blender's glTF importer, as a glTF animation), and on every shared
// character (one Blender run over all of them). Also: bad output paths give one line naming the file and leave nothing.
#include "core/anim/sample_clip.h"
#include "core/pose/named_pose.h"
#include "core/pose/pose_file.h"
#include "core/project/project.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/project/scene_weights.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "core/skin/skinning.h"
#include "support/blender_client.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace rs;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

RigPose every_control_turned(const Rig& rig, glm::vec3 degrees) {
    RigPose p = rest_pose(rig);
    for (auto& ch : p.channels) ch.rotate = degrees;
    return p;
}

// RigStudio's linear blend skinning of `pose`, as the viewport and the glTF export have it.
std::vector<glm::vec3> skinned(const Rig& rig, const RigPose& pose, const SkinWeights& w, const std::vector<glm::vec3>& rest) {
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    std::vector<glm::vec3> out(rest.size());
    skin_linear(w, rig_skinning_matrices(rig, state), rest, {}, out, {});
    return out;
}

float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    EXPECT_EQ(a.size(), b.size());
    float d = 0.0f;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, glm::distance(a[i], b[i]));
    return d;
}

// What RigStudio holds for one exported file.
struct Expected {
    std::string name, fbx;
    float height = 1.0f;
    std::vector<std::string> joints;  // the deform joints
    std::vector<glm::vec3> rest, posed;
    std::map<std::string, std::vector<glm::vec3>> clips;
    std::vector<bool> textured;  // per material: it has a texture
};

Expected expected_for(const std::string& name, const std::string& fbx, const Scene& scene, const Rig& rig, const RigPose& pose,
                      const SkinWeights& weights) {
    Expected e;
    e.name = name;
    e.fbx = fbx;
    e.height = rig.height;
    for (const Joint& j : rig.skeleton.joints)
        if (j.deform) e.joints.push_back(j.name);
    e.rest = scene.mesh.positions;
    e.posed = skinned(rig, pose, weights, e.rest);
    for (const Material& m : scene.mesh.materials) e.textured.push_back(m.base_color_texture >= 0);
    return e;
}

void expect_blender_sees(const Expected& e, const test::BlenderImport& b) {
    SCOPED_TRACE(e.name);
    EXPECT_EQ(b.armatures, 1);
    EXPECT_EQ(b.skinned_meshes, 1);
    EXPECT_EQ(b.bones.size(), e.joints.size());
    for (const std::string& joint : e.joints) EXPECT_NE(std::find(b.bones.begin(), b.bones.end(), joint), b.bones.end()) << joint;
    ASSERT_EQ(b.groups.size(), e.rest.size());
    EXPECT_EQ(std::count(b.groups.begin(), b.groups.end(), 0), 0);  // every vertex weighted
    ASSERT_EQ(b.positions.size(), e.rest.size());
    EXPECT_GT(max_distance(e.posed, e.rest), 0.02f * e.height);  // the pose is far from rest
    const float off = max_distance(b.positions, e.posed) / e.height;
    EXPECT_LT(off, 1e-4f);
    std::printf("fbx in blender: %s: skinned positions within %.2g of the height\n", e.name.c_str(), double(off));
    // Materials in order, each texture embedded and feeding its material's base colour
    // (a default material may follow for triangles that had none).
    ASSERT_GE(b.material_textured.size(), e.textured.size());
    EXPECT_EQ(std::vector<bool>(b.material_textured.begin(), b.material_textured.begin() + long(e.textured.size())), e.textured);
    EXPECT_EQ(b.clips.size(), e.clips.size());
    for (const auto& [clip, positions] : e.clips) {
        SCOPED_TRACE(clip);
        ASSERT_TRUE(b.clips.count(clip));
        EXPECT_LT(max_distance(b.clips.at(clip), positions), 1e-4f * e.height);
    }
}

}  // namespace

TEST(CliFbx, BundledSamplesPosedImportInBlenderAsInRigStudio) {
    const std::string dir = test::temp_dir();
    std::vector<Expected> expected;
    for (const char* sample : {"biped", "quadruped"}) {
        const std::string mesh = bundled_sample(sample), pose_file = dir + "/" + sample + "_pose.json", out = dir + "/" + sample + ".fbx";
        Scene scene = open_scene(mesh);
        const Rig rig = build_scene_rig(scene).result.rig;
        save_pose(rig, every_control_turned(rig, {8.0f, -6.0f, 12.0f}), pose_file);
        const auto r = test::run_rigstudio("export " + q(mesh) + " --pose " + q(pose_file) + " --out " + q(out));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_NE(r.out.find("FBX has no place for them"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("wrote " + out + " (" + std::to_string(fs::file_size(out)) + " bytes)"), std::string::npos) << r.out;
        const SkinWeights weights = scene_weights(scene, rig, 4, nullptr);  // what the command binds
        expected.push_back(expected_for(sample, out, scene, rig, load_pose(rig, pose_file), weights));
    }
    const test::BlenderResult blender = test::import_with_blender({expected[0].fbx, expected[1].fbx});
    ASSERT_TRUE(blender.ran) << blender.problem;
    for (size_t i = 0; i < expected.size(); ++i) expect_blender_sees(expected[i], blender.files[i]);
    // The biped's one material, with its base colour.
    ASSERT_EQ(blender.files[0].material_colors.size(), 1u);
    const Scene biped = open_scene(bundled_sample("biped"));
    const glm::vec4 colour = biped.mesh.materials.at(0).base_color;
    EXPECT_LT(glm::distance(blender.files[0].material_colors[0], colour), 1e-6f);
}

TEST(CliFbx, SavedPosesTravelAsTakesBlenderPlays) {
    const std::string dir = test::temp_dir();
    Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    NamedPose wave, crouch;
    wave.controls["R_shoulderFk_ctrl"].rotate = {0, 0, -70};
    wave.controls["L_elbowFk_ctrl"].rotate = {0, 0, 60};
    crouch.controls["C_body_ctrl"].translate = {0.0f, -0.2f, 0.0f};
    crouch.controls["C_chest_ctrl"].rotate = {0, 25, 0};
    scene.project.pose = wave;
    scene.project.library = {{"wave", wave, ""}, {"crouch", crouch, ""}};
    const std::string project = dir + "/biped.rig.json", out = dir + "/biped.fbx";
    save_project(scene.project, project);
    const auto r = test::run_rigstudio("export " + q(project) + " --poses-as-animations --out " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("2 poses as one-key animations"), std::string::npos) << r.out;

    const SkinWeights weights = scene_weights(scene, rig, 4, nullptr);
    Expected e = expected_for("biped takes", out, scene, rig, resolve_pose(rig, wave, project), weights);
    e.clips["wave"] = e.posed;
    e.clips["crouch"] = skinned(rig, resolve_pose(rig, crouch, project), weights, e.rest);
    EXPECT_GT(max_distance(e.clips["crouch"], e.posed), 0.02f * e.height);  // two different poses
    const test::BlenderResult blender = test::import_with_blender({out});
    ASSERT_TRUE(blender.ran) << blender.problem;
    // Blender puts the first take on the armature, so what it shows is "wave", the current pose.
    expect_blender_sees(e, blender.files[0]);
}

namespace {

// A project whose clip "step" (24 fps, frames 1 to 24, smooth) steps the left foot up and down
// again under an arm raised over the whole clip; empty when a command failed.
std::string keyed_step_project(const std::string& dir) {
    const std::string built = dir + "/b.rig.json", project = dir + "/k.rig.json";
    auto r = test::run_rigstudio("build " + q(bundled_sample("biped")) + " --save " + q(built));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    test::write_file(dir + "/rest.json", R"({"controls": {"L_legIk_ctrl": {}, "R_shoulderFk_ctrl": {}}})");
    test::write_file(dir + "/step.json", R"({"controls": {"L_legIk_ctrl": {"translate": [0, 0.2, 0.15], "attributes": {"footRoll": 20}}}})");
    test::write_file(dir + "/raise.json", R"({"controls": {"L_legIk_ctrl": {}, "R_shoulderFk_ctrl": {"rotate": [0, 0, -70]}}})");
    r = test::run_rigstudio("key " + q(built) + " --clip step --frame 1 --pose " + q(dir + "/rest.json") + " --frame 12 --pose " +
                            q(dir + "/step.json") + " --frame 24 --pose " + q(dir + "/raise.json") + " --interpolation smooth --out " +
                            q(project));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? project : "";
}

// The exported clip as Blender plays it, frame by frame, against RigStudio's own skinning of the
// clip: `take_first` is the Blender frame showing the clip's first frame.
void expect_blender_plays_the_step(const std::string& project, const std::string& out, int take_first, const char* what) {
    const Scene scene = open_scene(project);
    const Rig rig = build_scene_rig(scene).result.rig;
    ASSERT_EQ(scene.project.clips.size(), 1u);
    const Clip& clip = scene.project.clips[0];
    ASSERT_EQ(clip.start, 1);
    ASSERT_EQ(clip.end, 24);
    const SkinWeights weights = scene_weights(scene, rig, 4, nullptr);  // what the command binds
    const RigPose base = resolve_pose(rig, scene.project.pose, project);
    const std::vector<glm::vec3>& rest = scene.mesh.positions;
    const float height = rig.height;

    const test::BlenderResult blender = test::import_with_blender({out});
    ASSERT_TRUE(blender.ran) << blender.problem;
    const test::BlenderImport& b = blender.files[0];
    EXPECT_EQ(b.armatures, 1);
    EXPECT_EQ(b.skinned_meshes, 1);
    ASSERT_EQ(b.takes.size(), 1u);
    ASSERT_TRUE(b.takes.count("step"));
    const test::BlenderTake& take = b.takes.at("step");
    // Blender's timeline shows the clip's 24 frames at the clip's rate.
    EXPECT_EQ(take.first, take_first);
    EXPECT_EQ(take.last, take_first + 23);
    EXPECT_DOUBLE_EQ(take.fps, 24.0);
    ASSERT_EQ(take.frames.size(), 24u);
    float worst = 0.0f, moved = 0.0f;
    const std::vector<glm::vec3> first = skinned(rig, sample_clip(rig, clip, 1.0f, base), weights, rest);
    for (int f : {1, 6, 12, 18, 24}) {
        SCOPED_TRACE("frame " + std::to_string(f));
        const std::vector<glm::vec3> ours = skinned(rig, sample_clip(rig, clip, float(f), base), weights, rest);
        const std::vector<glm::vec3>& theirs = take.frames[size_t(f - clip.start)];
        ASSERT_EQ(theirs.size(), ours.size());
        worst = std::max(worst, max_distance(theirs, ours) / height);
        moved = std::max(moved, max_distance(ours, first) / height);
    }
    EXPECT_GT(moved, 0.05f);  // the clip moves the body, so a take played wrong shows
    EXPECT_LT(worst, 1e-4f);
    std::printf("%s in blender: 24 frames at 24 fps, vertices move %.2g of the height, frames 1 6 12 18 24 within %.2g\n", what,
                double(moved), double(worst));
}

}  // namespace

TEST(CliFbx, AKeyedClipIsATakeBlenderPlaysFrameByFrame) {
    const std::string dir = test::temp_dir();
    const std::string project = keyed_step_project(dir), out = dir + "/k.fbx";
    ASSERT_FALSE(project.empty());
    const auto r = test::run_rigstudio("export " + q(project) + " --clips all --out " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("1 clip baked as animations"), std::string::npos) << r.out;
    expect_blender_plays_the_step(project, out, 1, "fbx take");  // on RigStudio's frame numbers
}

// The glTF animation in Blender's glTF importer (issue #15: "so Blender ... plays it"), with the
// clip's keys kept where one control drives a joint and baked elsewhere.
TEST(CliFbx, AKeyedClipInTheGlbIsAnActionBlenderPlaysFrameByFrame) {
    const std::string dir = test::temp_dir();
    const std::string project = keyed_step_project(dir), out = dir + "/k.glb";
    ASSERT_FALSE(project.empty());
    const auto r = test::run_rigstudio("export " + q(project) + " --clips all --out " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_blender_plays_the_step(project, out, 0, "glb animation");  // glTF time 0 is Blender's frame 0
}

TEST(CliFbx, EverySharedCharacterImportsInBlenderAsInRigStudio) {
    RS_REQUIRE_SHARED_ASSET(probe, "Fox.glb");
    const auto characters = test::shared_characters();
    EXPECT_EQ(characters.size(), 16u);
    const std::string dir = test::temp_dir();
    std::vector<Expected> expected;
    std::vector<std::string> files;
    for (const test::SharedCharacter& c : characters) {
        Scene scene = test::open_character(c);  // the auto-fit places the widgets
        const Rig rig = build_scene_rig(scene).result.rig;
        const RigPose pose = every_control_turned(rig, {8.0f, -6.0f, 12.0f});
        const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton);
        const std::string out = dir + "/" + fs::path(c.name).stem().string() + ".fbx";
        export_scene(scene, rig, pose, weights, {}, out);
        expected.push_back(expected_for(c.name, out, scene, rig, pose, weights));
        files.push_back(out);
    }
    const test::BlenderResult blender = test::import_with_blender(files);
    ASSERT_TRUE(blender.ran) << blender.problem;
    ASSERT_EQ(blender.files.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) expect_blender_sees(expected[i], blender.files[i]);
}

TEST(CliFbx, BadOutputIsOneLineNamingTheFileAndLeavesNothing) {
    const std::string dir = test::temp_dir();
    const std::string mesh = bundled_sample("quadruped");
    const auto one_line = [](const std::string& err) { return std::count(err.begin(), err.end(), '\n') == 1; };
    // A missing directory.
    const std::string missing = dir + "/nowhere/out.fbx";
    auto r = test::run_rigstudio("export " + q(mesh) + " --out " + q(missing));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_EQ(r.err.find("rigstudio: " + missing + ": "), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/nowhere"));
    // A folder nobody may create files in, root included.
    r = test::run_rigstudio("export " + q(mesh) + " --out /proc/rigstudio_out.fbx");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_EQ(r.err.find("rigstudio: /proc/rigstudio_out.fbx: "), 0u) << r.err;
    // The output is a directory: it stays, and no temporary is left beside it.
    const std::string taken = dir + "/taken.fbx";
    fs::create_directories(taken + "/inside");
    r = test::run_rigstudio("export " + q(mesh) + " --out " + q(taken));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_EQ(r.err.find("rigstudio: " + taken + ": "), 0u) << r.err;
    EXPECT_TRUE(fs::is_directory(taken + "/inside"));
    // A bad pose: refused before writing, an old file kept as it was.
    const std::string old = dir + "/old.fbx";
    test::write_file(old, "the old export");
    test::write_file(dir + "/bad_pose.json", R"({"controls": {"L_nope_ctrl": {"rotate": [0, 0, 1]}}})");
    r = test::run_rigstudio("export " + q(mesh) + " --pose " + q(dir + "/bad_pose.json") + " --out " + q(old));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_EQ(test::read_file(old), "the old export");
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
    EXPECT_EQ(files, 2u);  // old.fbx and bad_pose.json: no temporary left
}
