// Animation clips exported as glTF animations: each clip a named animation on the deform
// joints, baked at its fps. Sampled at every frame by the glTF math (written here from the
// spec: LINEAR lerp and slerp between keys, node TRS down the hierarchy) and by three.js's
// loader and mixer for one clip, the joints are where RigStudio's own evaluation of the rig
// puts them at that frame, within 1e-5 of the character's height; the validator reports no
// errors and no warnings.
#include "core/anim/key_ops.h"
#include "core/anim/sample_clip.h"
#include "core/base/input_error.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sys/wait.h>

using namespace rs;

namespace {

struct Animated {
    Scene scene;
    Rig rig;
    SkinWeights weights;
};

void key_pose(const Rig& rig, Clip& clip, float frame, const std::map<std::string, glm::vec3>& translate,
              const std::map<std::string, glm::vec3>& rotate, Interpolation interp) {
    RigPose pose = rest_pose(rig);
    std::vector<int> controls;
    for (const auto& [name, t] : translate) pose.channels[rig.find_control(name)].translate = t;
    for (const auto& [name, r] : rotate) pose.channels[rig.find_control(name)].rotate = r;
    for (const auto& [name, t] : translate) controls.push_back(rig.find_control(name));
    for (const auto& [name, r] : rotate) controls.push_back(rig.find_control(name));
    set_keys(rig, clip, pose, frame, controls, interp);
}

// The biped with two clips: "walk" (24 fps, 1..24, smooth: a foot step, the body bobbing, an
// arm swinging through 180 degrees, the chest turning) and "wave" (30 fps, 0..15, linear, the
// other arm and foot roll, which IK carries to the ankle).
Animated animated_biped() {
    Animated a{open_scene(bundled_sample("biped")), {}, {}};
    a.rig = build_scene_rig(a.scene).result.rig;
    a.weights = bind_skin(a.scene.mesh, a.rig.skeleton);
    const Rig& rig = a.rig;
    Clip walk;
    walk.name = "walk";
    const float h = rig.height;
    key_pose(rig, walk, 1, {{"L_legIk_ctrl", {0, 0, 0}}, {"C_body_ctrl", {0, 0, 0}}},
             {{"L_shoulderFk_ctrl", {0, 0, -170}}, {"C_chest_ctrl", {0, 0, 0}}}, Interpolation::Smooth);
    key_pose(rig, walk, 12, {{"L_legIk_ctrl", {0, 0.1f * h, 0.15f * h}}, {"C_body_ctrl", {0, -0.03f * h, 0.05f * h}}},
             {{"L_shoulderFk_ctrl", {20, 10, 170}}, {"C_chest_ctrl", {0, 25, 5}}}, Interpolation::Smooth);
    key_pose(rig, walk, 24, {{"L_legIk_ctrl", {0, 0, 0.3f * h}}, {"C_body_ctrl", {0, 0, 0.1f * h}}},
             {{"L_shoulderFk_ctrl", {0, 0, -100}}, {"C_chest_ctrl", {0, -10, 0}}}, Interpolation::Smooth);
    Clip wave;
    wave.name = "wave";
    wave.fps = 30;
    wave.start = 0;
    wave.end = 15;
    RigPose p = rest_pose(rig);
    const int arm = rig.find_control("R_shoulderFk_ctrl"), foot = rig.find_control("R_legIk_ctrl");
    set_keys(rig, wave, p, 0, {arm, foot}, Interpolation::Linear);
    p.channels[arm].rotate = {0, -30, 80};
    p.attributes[rig.find_attribute(foot, "footRoll")] = 40.0f;
    set_keys(rig, wave, p, 15, {arm, foot}, Interpolation::Linear);
    a.scene.project.clips = {walk, wave};
    return a;
}

tinygltf::Model load_glb(const std::string& path) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
    return model;
}

template <int N>
std::vector<glm::vec<N, float>> read_floats(const tinygltf::Model& m, int accessor) {
    const tinygltf::Accessor& a = m.accessors[accessor];
    const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
    const float* p = reinterpret_cast<const float*>(m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset);
    std::vector<glm::vec<N, float>> out(a.count);
    for (size_t i = 0; i < a.count; ++i)
        for (int k = 0; k < N; ++k) out[i][k] = p[i * N + k];
    return out;
}

// The glTF spec's LINEAR sampling at time t: the keys around t, lerp (translation) or slerp
// (rotation, x y z w) by the fraction between them.
glm::vec4 sample_linear(const std::vector<float>& times, const std::vector<glm::vec4>& values, float t, bool rotation) {
    if (t <= times.front()) return values.front();
    if (t >= times.back()) return values.back();
    size_t k = 0;
    while (times[k + 1] < t) ++k;
    const float s = (t - times[k]) / (times[k + 1] - times[k]);
    if (!rotation) return glm::mix(values[k], values[k + 1], s);
    const glm::quat a(values[k].w, values[k].x, values[k].y, values[k].z), b(values[k + 1].w, values[k + 1].x, values[k + 1].y, values[k + 1].z);
    const glm::quat q = glm::slerp(a, b, s);
    return {q.x, q.y, q.z, q.w};
}

// World positions of every node of the file with the named animation applied at time t.
std::map<std::string, glm::vec3> gltf_joints_at(const tinygltf::Model& m, const std::string& clip, float t) {
    std::vector<glm::vec3> translation(m.nodes.size(), glm::vec3(0.0f));
    std::vector<glm::quat> rotation(m.nodes.size(), glm::quat(1, 0, 0, 0));
    for (size_t n = 0; n < m.nodes.size(); ++n) {
        if (m.nodes[n].translation.size() == 3) translation[n] = {float(m.nodes[n].translation[0]), float(m.nodes[n].translation[1]), float(m.nodes[n].translation[2])};
        if (m.nodes[n].rotation.size() == 4) rotation[n] = glm::quat(float(m.nodes[n].rotation[3]), float(m.nodes[n].rotation[0]), float(m.nodes[n].rotation[1]), float(m.nodes[n].rotation[2]));
    }
    for (const tinygltf::Animation& a : m.animations) {
        if (a.name != clip) continue;
        for (const tinygltf::AnimationChannel& ch : a.channels) {
            const tinygltf::AnimationSampler& s = a.samplers[ch.sampler];
            EXPECT_EQ(s.interpolation, "LINEAR");
            std::vector<float> times;
            for (const auto& v : read_floats<1>(m, s.input)) times.push_back(v.x);
            const bool rot = ch.target_path == "rotation";
            std::vector<glm::vec4> values;
            if (rot) values = read_floats<4>(m, s.output);
            else
                for (const glm::vec3& v : read_floats<3>(m, s.output)) values.emplace_back(v, 0.0f);
            const glm::vec4 v = sample_linear(times, values, t, rot);
            if (rot) rotation[ch.target_node] = glm::quat(v.w, v.x, v.y, v.z);
            else translation[ch.target_node] = glm::vec3(v);
        }
    }
    std::vector<int> parent(m.nodes.size(), -1);
    for (size_t n = 0; n < m.nodes.size(); ++n)
        for (int c : m.nodes[n].children) parent[c] = int(n);
    std::vector<glm::mat4> world(m.nodes.size());
    std::map<std::string, glm::vec3> out;
    for (size_t n = 0; n < m.nodes.size(); ++n) {  // parents come first in our files
        const glm::mat4 local = glm::translate(glm::mat4(1.0f), translation[n]) * glm::mat4_cast(rotation[n]);
        world[n] = parent[n] >= 0 ? world[parent[n]] * local : local;
        out[m.nodes[n].name] = glm::vec3(world[n][3]);
    }
    return out;
}

// RigStudio's own joint positions at a frame of the clip.
std::map<std::string, glm::vec3> rig_joints_at(const Rig& rig, const Clip& clip, float frame) {
    RigState state;
    state.resize(rig);
    evaluate(rig, sample_clip(rig, clip, frame, rest_pose(rig)), state);
    std::map<std::string, glm::vec3> out;
    for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
        out[rig.skeleton.joints[j].name] = glm::vec3(joint_world(rig, state, int(j))[3]);
    return out;
}

struct ThreeJoints {
    std::string problem;
    std::map<std::string, std::vector<glm::vec3>> joints;  // per joint, per time
};

ThreeJoints three_joints(const std::string& file, const std::string& clip, const std::vector<float>& times) {
    ThreeJoints r;
    const std::string dir = test::temp_dir();
    std::string list;
    for (float t : times) list += (list.empty() ? "" : ",") + std::to_string(double(t));
    const std::string cmd = "node '" + test::bundled_asset("../tests/support/joints_with_three.mjs") + "' '" + file +
                            "' --clip '" + clip + "' --times " + list + " >'" + dir + "/out' 2>'" + dir + "/err' </dev/null";
    const int status = std::system(cmd.c_str());
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        r.problem = "joints_with_three.mjs failed: " + test::read_file(dir + "/err");
        return r;
    }
    const nlohmann::json j = nlohmann::json::parse(test::read_file(dir + "/out"), nullptr, false);
    if (!j.is_object() || !j.contains("joints")) {
        r.problem = "joints_with_three.mjs printed no joints";
        return r;
    }
    for (const auto& [name, v] : j["joints"].items())
        for (size_t i = 0; i + 2 < v.size(); i += 3) r.joints[name].emplace_back(v[i].get<float>(), v[i + 1].get<float>(), v[i + 2].get<float>());
    return r;
}

}  // namespace

TEST(AnimExport, EveryFrameOfEveryClipMatchesTheRigByTheGltfMath) {
    const Animated a = animated_biped();
    ExportOptions options;
    options.clips = {"all"};
    const std::string out = test::temp_dir() + "/animated.glb";
    const ExportReport report = export_scene(a.scene, a.rig, rest_pose(a.rig), a.weights, options, out);
    EXPECT_EQ(report.animations, (std::vector<std::string>{"walk", "wave"}));
    RS_EXPECT_VALID_GLTF(out);
    const tinygltf::Model m = load_glb(out);
    ASSERT_EQ(m.animations.size(), 2u);
    const ExportSkeleton skeleton = export_skeleton(a.rig.skeleton);
    for (const Clip& clip : a.scene.project.clips) {
        SCOPED_TRACE(clip.name);
        float worst = 0.0f, moved = 0.0f;
        const std::map<std::string, glm::vec3> first = rig_joints_at(a.rig, clip, float(clip.start));
        for (int f = clip.start; f <= clip.end; ++f) {
            const std::map<std::string, glm::vec3> gltf = gltf_joints_at(m, clip.name, clip.seconds(float(f)));
            const std::map<std::string, glm::vec3> rig = rig_joints_at(a.rig, clip, float(f));
            for (const std::string& name : skeleton.names) {
                ASSERT_TRUE(gltf.count(name)) << name;
                worst = std::max(worst, glm::distance(gltf.at(name), rig.at(name)));
                moved = std::max(moved, glm::distance(rig.at(name), first.at(name)));
            }
        }
        EXPECT_LT(worst, 1e-5f * a.rig.height) << "worst joint error over " << clip.frame_count() << " frames";
        EXPECT_GT(moved, 0.05f * a.rig.height);  // the clip moves the joints: the test can fail
        // One key per frame, at (frame - start) / fps.
        const tinygltf::Animation& anim = m.animations[clip.name == "walk" ? 0 : 1];
        EXPECT_EQ(anim.name, clip.name);
        EXPECT_EQ(anim.channels.size(), 2 * skeleton.joints.size());
        const tinygltf::Accessor& times = m.accessors[anim.samplers[0].input];
        EXPECT_EQ(times.count, size_t(clip.frame_count()));
        EXPECT_NEAR(times.maxValues[0], double(clip.frame_count() - 1) / clip.fps, 1e-6);
    }
}

TEST(AnimExport, ThreeJsPlaysTheWalkAsTheRigDoes) {
    const Animated a = animated_biped();
    ExportOptions options;
    options.clips = {"walk"};
    const std::string out = test::temp_dir() + "/walk.glb";
    const ExportReport report = export_scene(a.scene, a.rig, rest_pose(a.rig), a.weights, options, out);
    EXPECT_EQ(report.animations, (std::vector<std::string>{"walk"}));
    const Clip& walk = a.scene.project.clips[0];
    std::vector<float> times;
    for (int f = walk.start; f <= walk.end; ++f) times.push_back(walk.seconds(float(f)));
    const ThreeJoints three = three_joints(out, "walk", times);
    ASSERT_TRUE(three.problem.empty()) << three.problem;
    const ExportSkeleton skeleton = export_skeleton(a.rig.skeleton);
    ASSERT_EQ(three.joints.size(), skeleton.joints.size());
    float worst = 0.0f;
    for (int f = walk.start; f <= walk.end; ++f) {
        const std::map<std::string, glm::vec3> rig = rig_joints_at(a.rig, walk, float(f));
        for (const std::string& name : skeleton.names) {
            ASSERT_EQ(three.joints.at(name).size(), times.size()) << name;
            worst = std::max(worst, glm::distance(three.joints.at(name)[size_t(f - walk.start)], rig.at(name)));
        }
    }
    EXPECT_LT(worst, 1e-5f * a.rig.height);
}

TEST(AnimExport, AClipTheProjectLacksIsAnErrorNamingIt) {
    const Animated a = animated_biped();
    ExportOptions options;
    options.clips = {"walk", "run"};
    const std::string out = test::temp_dir() + "/x.glb";
    try {
        export_scene(a.scene, a.rig, rest_pose(a.rig), a.weights, options, out);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), out + ": the project has no clip 'run'");
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}
