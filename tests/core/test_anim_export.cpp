// Animation clips exported as glTF animations: each clip a named animation on the deform
// joints, baked at its fps. Sampled at every frame by the glTF math (written here from the
// spec: STEP, LINEAR lerp and slerp, CUBICSPLINE Hermite, node TRS down the hierarchy) and by three.js's
// loader and mixer for one clip, the joints are where RigStudio's own evaluation of the rig
// puts them at that frame, within 1e-5 of the character's height; the validator reports no
// errors and no warnings.
#include "core/anim/key_ops.h"
#include "core/anim/sample_clip.h"
#include "core/base/input_error.h"
#include "core/export/bake_clip.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdio>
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

// The glTF spec's sampling at time t, for values of N floats (a CUBICSPLINE output holds per
// key an in-tangent, the value and an out-tangent): before the first key the first value,
// after the last the last; STEP holds key k; LINEAR lerps (translation) or slerps (rotation,
// x y z w) by the fraction s between keys k and k + 1; CUBICSPLINE is the Hermite
// (2s^3 - 3s^2 + 1) v_k + td (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1 + td (s^3 - s^2) a_k+1
// with td the interval in seconds, b_k key k's out-tangent, a_k+1 the next key's in-tangent
// (a rotation normalised after).
glm::vec4 sample_gltf(const std::string& interpolation, const std::vector<float>& times, const std::vector<glm::vec4>& values, float t,
                      bool rotation) {
    const bool cubic = interpolation == "CUBICSPLINE";
    const auto value = [&](size_t k) { return values[cubic ? 3 * k + 1 : k]; };
    if (t <= times.front()) return value(0);
    if (t >= times.back()) return value(times.size() - 1);
    size_t k = 0;
    while (times[k + 1] <= t) ++k;
    const float td = times[k + 1] - times[k], s = (t - times[k]) / td;
    if (interpolation == "STEP") return value(k);
    if (cubic) {
        const float s2 = s * s, s3 = s2 * s;
        const glm::vec4 v = (2 * s3 - 3 * s2 + 1) * value(k) + td * (s3 - 2 * s2 + s) * values[3 * k + 2] + (-2 * s3 + 3 * s2) * value(k + 1) +
                            td * (s3 - s2) * values[3 * k + 3];
        return rotation ? glm::normalize(v) : v;
    }
    EXPECT_EQ(interpolation, "LINEAR");
    if (!rotation) return glm::mix(value(k), value(k + 1), s);
    const glm::vec4 a4 = value(k), b4 = value(k + 1);
    const glm::quat a(a4.w, a4.x, a4.y, a4.z), b(b4.w, b4.x, b4.y, b4.z);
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
            std::vector<float> times;
            for (const auto& v : read_floats<1>(m, s.input)) times.push_back(v.x);
            const bool rot = ch.target_path == "rotation";
            std::vector<glm::vec4> values;
            if (rot) values = read_floats<4>(m, s.output);
            else
                for (const glm::vec3& v : read_floats<3>(m, s.output)) values.emplace_back(v, 0.0f);
            const glm::vec4 v = sample_gltf(s.interpolation, times, values, t, rot);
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
    for (float t : times) {
        char exact[32];  // the float's exact value: a STEP key's time must not read as just before it
        std::snprintf(exact, sizeof exact, "%.17g", double(t));
        list += (list.empty() ? "" : ",") + std::string(exact);
    }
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
        // The baked channels: one key per frame, at (frame - start) / fps; every channel spans the clip.
        const tinygltf::Animation& anim = m.animations[clip.name == "walk" ? 0 : 1];
        EXPECT_EQ(anim.name, clip.name);
        EXPECT_EQ(anim.channels.size(), 2 * skeleton.joints.size());
        size_t most = 0;
        for (const tinygltf::AnimationSampler& s : anim.samplers) {
            const tinygltf::Accessor& times = m.accessors[s.input];
            most = std::max(most, times.count);
            EXPECT_NEAR(times.maxValues[0], double(clip.frame_count() - 1) / clip.fps, 1e-6);
        }
        EXPECT_EQ(most, size_t(clip.frame_count()));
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

namespace {

// An FK-only clip on the biped, 24 fps, frames 1..24, keys on 1, 12 and 24: the jaw opening and
// closing about its X axis alone (linear), the right clavicle held on three poses of all three
// axes (stepped), the root carried forward and sideways (smooth translation), and the left
// clavicle turning about Y and Z at once (linear: an Euler blend of two axes, no slerp).
Clip fk_clip(const Rig& rig) {
    Clip fk;
    fk.name = "fk";
    const float h = rig.height;
    key_pose(rig, fk, 1, {}, {{"C_jaw_ctrl", {0, 0, 0}}}, Interpolation::Linear);
    key_pose(rig, fk, 12, {}, {{"C_jaw_ctrl", {25, 0, 0}}}, Interpolation::Linear);
    key_pose(rig, fk, 24, {}, {{"C_jaw_ctrl", {5, 0, 0}}}, Interpolation::Linear);
    key_pose(rig, fk, 1, {}, {{"R_clavicle_ctrl", {10, 0, 0}}}, Interpolation::Stepped);
    key_pose(rig, fk, 12, {}, {{"R_clavicle_ctrl", {0, -15, 20}}}, Interpolation::Stepped);
    key_pose(rig, fk, 24, {}, {{"R_clavicle_ctrl", {5, 5, 5}}}, Interpolation::Stepped);
    key_pose(rig, fk, 1, {{"C_root_ctrl", {0, 0, 0}}}, {}, Interpolation::Smooth);
    key_pose(rig, fk, 12, {{"C_root_ctrl", {0.05f * h, 0, 0.1f * h}}}, {}, Interpolation::Smooth);
    key_pose(rig, fk, 24, {{"C_root_ctrl", {0.1f * h, 0, 0.3f * h}}}, {}, Interpolation::Smooth);
    key_pose(rig, fk, 1, {}, {{"L_clavicle_ctrl", {0, 0, 0}}}, Interpolation::Linear);
    key_pose(rig, fk, 12, {}, {{"L_clavicle_ctrl", {0, 30, -40}}}, Interpolation::Linear);
    key_pose(rig, fk, 24, {}, {{"L_clavicle_ctrl", {0, -20, 10}}}, Interpolation::Linear);
    return fk;
}

struct Sampler {
    std::string interpolation;
    size_t keys = 0;
};

// The sampler moving the named joint's path in the file's first animation.
Sampler sampler_of(const tinygltf::Model& m, const std::string& joint, const std::string& path) {
    for (const tinygltf::AnimationChannel& ch : m.animations[0].channels)
        if (m.nodes[ch.target_node].name == joint && ch.target_path == path) {
            const tinygltf::AnimationSampler& s = m.animations[0].samplers[ch.sampler];
            return {s.interpolation, m.accessors[s.input].count};
        }
    return {};
}

size_t total_keys(const tinygltf::Model& m) {
    size_t n = 0;
    for (const tinygltf::AnimationSampler& s : m.animations[0].samplers) n += m.accessors[s.input].count;
    return n;
}

// The exported joint's local rotation at any frame by RigStudio's own evaluation.
glm::dquat local_rotation_at(const Rig& rig, const Clip& clip, float frame, const std::string& joint) {
    const ExportSkeleton skeleton = export_skeleton(rig.skeleton);
    RigState state;
    state.resize(rig);
    evaluate(rig, sample_clip(rig, clip, frame, rest_pose(rig)), state);
    std::vector<glm::mat4> world(rig.skeleton.joints.size());
    for (size_t j = 0; j < world.size(); ++j) world[j] = joint_world(rig, state, int(j));
    const LocalPose local = local_pose(skeleton, world);
    for (size_t e = 0; e < skeleton.names.size(); ++e)
        if (skeleton.names[e] == joint) return local.local[e].rotation;
    ADD_FAILURE() << "no exported joint " << joint;
    return {};
}

}  // namespace

TEST(AnimExport, AnFkClipKeepsItsKeysWhereOneControlDrivesAJoint) {
    Animated a = animated_biped();
    a.scene.project.clips = {fk_clip(a.rig)};
    const Clip& fk = a.scene.project.clips[0];
    ExportOptions options;
    options.clips = {"fk"};
    const std::string kept_path = test::temp_dir() + "/fk_kept.glb", baked_path = test::temp_dir() + "/fk_baked.glb";
    export_scene(a.scene, a.rig, rest_pose(a.rig), a.weights, options, kept_path);
    options.keep_keys = false;  // --bake-all
    export_scene(a.scene, a.rig, rest_pose(a.rig), a.weights, options, baked_path);
    RS_EXPECT_VALID_GLTF(kept_path);
    RS_EXPECT_VALID_GLTF(baked_path);
    const tinygltf::Model kept = load_glb(kept_path), baked = load_glb(baked_path);
    ASSERT_EQ(kept.animations.size(), 1u);

    // Kept as the keys: 3 keys each, the jaw's one-axis turn LINEAR, the stepped clavicle STEP,
    // the root's smooth translation CUBICSPLINE; the root's unkeyed rotation held on the clip's
    // first and last frames; the two-axis clavicle and every joint IK or a blend moves baked.
    const auto expect = [&](const char* joint, const char* path, const char* interpolation, size_t keys) {
        const Sampler s = sampler_of(kept, joint, path);
        EXPECT_EQ(s.interpolation, interpolation) << joint << " " << path;
        EXPECT_EQ(s.keys, keys) << joint << " " << path;
    };
    const size_t frames = size_t(fk.frame_count());
    expect("C_jaw_jnt", "rotation", "LINEAR", 3);
    expect("R_clavicle_jnt", "rotation", "STEP", 3);
    expect("C_root_jnt", "translation", "CUBICSPLINE", 3);
    expect("C_root_jnt", "rotation", "STEP", 2);
    expect("L_clavicle_jnt", "rotation", "LINEAR", frames);
    expect("L_shoulder_jnt", "rotation", "LINEAR", frames);  // under the IK/FK blend
    expect("L_ankle_jnt", "rotation", "LINEAR", frames);
    EXPECT_EQ(sampler_of(baked, "C_jaw_jnt", "rotation").keys, frames);
    const size_t kept_keys = total_keys(kept), baked_keys = total_keys(baked);
    std::printf("fk clip: %zu sampler keys kept, %zu baked (%zu channels)\n", kept_keys, baked_keys, kept.animations[0].channels.size());
    EXPECT_LT(kept_keys, baked_keys);
    EXPECT_EQ(baked_keys, frames * kept.animations[0].channels.size());

    // The same joints at every frame by the glTF math, both files; the kept keys also between
    // frames (every half frame) on the joints they alone move, where they follow the rig's own
    // curves exactly (baked frames only meet the rig on the frames).
    const ExportSkeleton skeleton = export_skeleton(a.rig.skeleton);
    float worst_kept = 0.0f, worst_between = 0.0f, worst_baked = 0.0f, moved = 0.0f;
    const std::map<std::string, glm::vec3> first = rig_joints_at(a.rig, fk, 1.0f);
    for (float f = float(fk.start); f <= float(fk.end); f += 0.5f) {
        const std::map<std::string, glm::vec3> rig = rig_joints_at(a.rig, fk, f);
        const std::map<std::string, glm::vec3> k = gltf_joints_at(kept, "fk", fk.seconds(f));
        const bool whole = f == std::floor(f);
        const std::map<std::string, glm::vec3> b = whole ? gltf_joints_at(baked, "fk", fk.seconds(f)) : rig;
        for (const std::string& name : skeleton.names) {
            if (whole) worst_kept = std::max(worst_kept, glm::distance(k.at(name), rig.at(name)));
            else if (name == "C_jaw_jnt" || name == "C_root_jnt" || name == "R_clavicle_jnt")
                worst_between = std::max(worst_between, glm::distance(k.at(name), rig.at(name)));
            worst_baked = std::max(worst_baked, glm::distance(b.at(name), rig.at(name)));
            moved = std::max(moved, glm::distance(rig.at(name), first.at(name)));
        }
    }
    std::printf("fk clip: worst joint error kept %.3g, kept between frames %.3g, baked %.3g (of the height %.3g)\n", worst_kept,
                worst_between, worst_baked, a.rig.height);
    EXPECT_LT(worst_kept, 1e-5f * a.rig.height);
    EXPECT_LT(worst_between, 1e-5f * a.rig.height);
    EXPECT_LT(worst_baked, 1e-5f * a.rig.height);
    EXPECT_GT(moved, 0.1f * a.rig.height);

    // Why the two-axis clavicle is baked: halfway between its keys the slerp of the keyed
    // rotations is not the rig's linear Euler blend, while for the one-axis jaw it is.
    const auto slerp_error = [&](const char* joint) {
        const glm::dquat q1 = local_rotation_at(a.rig, fk, 1.0f, joint), q12 = local_rotation_at(a.rig, fk, 12.0f, joint);
        const glm::dquat mid = local_rotation_at(a.rig, fk, 6.5f, joint);
        const glm::dquat s = glm::slerp(q1, glm::dot(q1, q12) < 0.0 ? -q12 : q12, 0.5);
        return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(s, mid))));
    };
    const double jaw = slerp_error("C_jaw_jnt"), clavicle = slerp_error("L_clavicle_jnt");
    std::printf("slerp of the keys halfway against the rig: jaw %.3g rad, two-axis clavicle %.3g rad\n", jaw, clavicle);
    EXPECT_LT(jaw, 1e-6);
    EXPECT_GT(clavicle, 1e-3);

    // three.js plays the kept STEP, LINEAR and CUBICSPLINE samplers as the rig moves.
    std::vector<float> times;
    for (int f = fk.start; f <= fk.end; ++f) times.push_back(fk.seconds(float(f)));
    const ThreeJoints three = three_joints(kept_path, "fk", times);
    ASSERT_TRUE(three.problem.empty()) << three.problem;
    float worst_three = 0.0f;
    for (int f = fk.start; f <= fk.end; ++f) {
        const std::map<std::string, glm::vec3> rig = rig_joints_at(a.rig, fk, float(f));
        for (const std::string& name : skeleton.names)
            worst_three = std::max(worst_three, glm::distance(three.joints.at(name)[size_t(f - fk.start)], rig.at(name)));
    }
    std::printf("fk clip, three.js: worst joint error %.3g\n", worst_three);
    EXPECT_LT(worst_three, 1e-5f * a.rig.height);
}
