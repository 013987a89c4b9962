// glTF export round trips: RigStudio reads its own export back (core/io/gltf_load.h) and finds
// the joints, hierarchy, bind matrices, weights and poses it wrote; skinning from the file
// matches RigStudio's own skinning; reopening restores the widgets and rebuilds the same rig;
// and a failed export leaves no file behind.
#include "core/base/input_error.h"
#include "core/export/export_skeleton.h"
#include "core/export/export_weights.h"
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "core/pose/named_pose.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <tiny_gltf.h>

#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace rs;

namespace {

struct Character {
    Scene scene;
    Rig rig;
    SkinWeights weights;
};

Character character(const std::string& sample, int influences = 4) {
    Character c{open_scene(bundled_sample(sample)), {}, {}};
    c.rig = build_scene_rig(c.scene).result.rig;
    WeightOptions w;
    w.max_influences = influences;
    c.weights = bind_skin(c.scene.mesh, c.rig.skeleton, w);
    return c;
}

void set_control(NamedPose& pose, const std::string& control, glm::vec3 translate, glm::vec3 rotate,
                 std::map<std::string, float> attributes = {}) {
    pose.controls[control] = {translate, rotate, std::move(attributes)};
}

// A pose that moves every part of the biped: FK and IK limbs, an arm and a leg stretched past
// their reach, the spine stretched by its chest control, fingers curled, the body turned.
NamedPose action_pose(float h) {
    NamedPose p;
    set_control(p, "C_root_ctrl", {0.1f * h, 0.0f, 0.05f * h}, {0, 15, 0});
    set_control(p, "C_body_ctrl", {0.02f * h, -0.05f * h, 0.0f}, {5, 20, 0});
    set_control(p, "C_chest_ctrl", {0.0f, 0.08f * h, 0.0f}, {10, 25, -5});
    set_control(p, "C_head_ctrl", {}, {15, -30, 0});
    set_control(p, "L_armSettings_ctrl", {}, {}, {{"ikFk", 100.0f}, {"stretch", 1.0f}});
    set_control(p, "L_armIk_ctrl", {0.4f * h, -0.2f * h, 0.3f * h}, {20, 0, 30});
    set_control(p, "R_shoulderFk_ctrl", {}, {0, 10, 40});
    set_control(p, "R_elbowFk_ctrl", {}, {0, 0, 60});
    set_control(p, "R_wristFk_ctrl", {}, {45, 0, 10});
    set_control(p, "L_hand_ctrl", {}, {}, {{"curl", 70.0f}, {"spread", 20.0f}});
    set_control(p, "L_legIk_ctrl", {0.0f, 0.15f * h, 0.1f * h}, {}, {{"footRoll", 25.0f}});
    set_control(p, "R_legSettings_ctrl", {}, {}, {{"stretch", 1.0f}});
    set_control(p, "R_legIk_ctrl", {0.0f, -0.3f * h, 0.0f}, {});
    return p;
}

std::vector<glm::mat4> rig_skin_matrices(const Rig& rig, const RigPose& pose) {
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    const std::vector<glm::mat4> ibm = inverse_bind_matrices(rig.skeleton);
    std::vector<glm::mat4> m(ibm.size());
    for (size_t j = 0; j < m.size(); ++j) m[j] = joint_world(rig, state, int(j)) * ibm[j];
    return m;
}

std::vector<glm::vec3> skin_positions(const SkinWeights& w, const std::vector<glm::mat4>& matrices, const std::vector<glm::vec3>& positions) {
    std::vector<glm::vec3> out(positions.size());
    skin_linear(w, matrices, positions, {}, out, {});
    return out;
}

// The skinned positions as an engine computes them from the file alone: node TRS -> world,
// times the inverse bind matrix, blended by the file's weights.
std::vector<glm::vec3> file_skinned(const std::string& path, const std::vector<GltfJointPose>* pose = nullptr) {
    const GltfSkin skin = read_gltf_skin(path);
    const std::vector<glm::mat4> world = gltf_joint_world(skin, pose ? *pose : skin.nodes);
    std::vector<glm::mat4> m(world.size());
    for (size_t j = 0; j < m.size(); ++j) m[j] = world[j] * skin.inverse_bind[j];
    return skin_positions(skin.weights, m, load_mesh(path).positions);
}

float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    EXPECT_EQ(a.size(), b.size());
    float d = 0.0f;
    for (size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, glm::distance(a[i], b[i]));
    return d;
}

// Per vertex: joint name -> weight.
std::vector<std::map<std::string, float>> by_name(const SkinWeights& w, const std::vector<std::string>& names) {
    std::vector<std::map<std::string, float>> out(w.vertex_count());
    for (size_t v = 0; v < out.size(); ++v)
        for (int k = 0; k < w.slots; ++k)
            if (w.weights[v * w.slots + k] > 0.0f) out[v][names[w.bones[v * w.slots + k]]] += w.weights[v * w.slots + k];
    return out;
}

std::vector<std::string> joint_names(const Skeleton& s) {
    std::vector<std::string> names;
    for (const Joint& j : s.joints) names.push_back(j.name);
    return names;
}

tinygltf::Model load_raw(const std::string& path) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &err, &warn, path) : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    EXPECT_TRUE(ok) << err;
    return model;
}

}  // namespace

TEST(GltfExport, JointsHierarchyBindMatricesAndWeightsReadBackAsWritten) {
    const Character c = character("biped");
    const std::string out = test::temp_dir() + "/biped.glb";
    const ExportReport report = export_scene(c.scene, c.rig, rest_pose(c.rig), c.weights, {}, out);
    const GltfSkin skin = read_gltf_skin(out);

    // The deform joints only, in skeleton order, named as in RigStudio; tips stay out.
    std::vector<int> deform;
    for (size_t j = 0; j < c.rig.skeleton.joints.size(); ++j)
        if (c.rig.skeleton.joints[j].deform) deform.push_back(int(j));
    ASSERT_EQ(skin.names.size(), deform.size());
    EXPECT_EQ(report.joints, deform.size());
    EXPECT_EQ(deform.size(), 60u);  // the biped's 74 joints less its 14 tips
    const std::vector<glm::mat4> ibm = inverse_bind_matrices(c.rig.skeleton);
    for (size_t e = 0; e < deform.size(); ++e) {
        const Joint& joint = c.rig.skeleton.joints[deform[e]];
        EXPECT_EQ(skin.names[e], joint.name);
        EXPECT_EQ(skin.parents[e] < 0 ? std::string() : skin.names[skin.parents[e]],
                  joint.parent < 0 ? std::string() : c.rig.skeleton.joints[joint.parent].name);
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row)
                EXPECT_NEAR(skin.inverse_bind[e][col][row], ibm[deform[e]][col][row], 2e-6f * c.rig.height) << joint.name;
        EXPECT_EQ(skin.nodes[e].scale, glm::vec3(1.0f)) << joint.name;
    }
    EXPECT_EQ(std::count(skin.parents.begin(), skin.parents.end(), -1), 1);  // one root
    EXPECT_EQ(skin.skeleton, 0);

    // Weights per vertex by joint name, in the mesh's vertex order.
    ASSERT_EQ(skin.weights.vertex_count(), c.scene.mesh.vertex_count());
    const auto ours = by_name(c.weights, joint_names(c.rig.skeleton)), theirs = by_name(skin.weights, skin.names);
    for (size_t v = 0; v < ours.size(); ++v) {
        ASSERT_EQ(ours[v].size(), theirs[v].size()) << "vertex " << v;
        for (const auto& [name, w] : ours[v]) ASSERT_NEAR(theirs[v].at(name), w, 1e-6f) << "vertex " << v << " " << name;
    }
}

TEST(GltfExport, FileIsGameSafeByConstruction) {
    const Character c = character("biped");
    const std::string out = test::temp_dir() + "/biped.glb";
    export_scene(c.scene, c.rig, rest_pose(c.rig), c.weights, {}, out);
    const tinygltf::Model m = load_raw(out);
    // Nodes: the mesh and the deform joints, nothing else (no controls, widgets or helpers).
    ASSERT_EQ(m.nodes.size(), 61u);
    EXPECT_EQ(m.nodes[0].mesh, 0);
    EXPECT_EQ(m.nodes[0].skin, 0);
    EXPECT_TRUE(m.nodes[0].translation.empty() && m.nodes[0].rotation.empty() && m.nodes[0].matrix.empty());
    for (size_t n = 1; n < m.nodes.size(); ++n) {
        EXPECT_TRUE(m.nodes[n].name.ends_with("_jnt")) << m.nodes[n].name;
        EXPECT_EQ(m.nodes[n].scale, (std::vector<double>{1, 1, 1}));
    }
    EXPECT_EQ(m.scenes[0].nodes, (std::vector<int>{0, 1}));  // the mesh and one root joint
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].skeleton, 1);
    const tinygltf::Primitive& prim = m.meshes[0].primitives[0];
    for (const char* a : {"POSITION", "NORMAL", "TEXCOORD_0", "JOINTS_0", "WEIGHTS_0"}) EXPECT_TRUE(prim.attributes.count(a)) << a;
    EXPECT_FALSE(prim.attributes.count("JOINTS_1"));  // 4 influences unless 8 were chosen
    EXPECT_EQ(m.accessors[prim.attributes.at("JOINTS_0")].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);  // 60 joints
    EXPECT_EQ(m.accessors[prim.attributes.at("WEIGHTS_0")].componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    // Weights sum to 1, unused slots are joint 0 with weight 0, no joint twice.
    const GltfSkin skin = read_gltf_skin(out);
    for (size_t v = 0; v < skin.weights.vertex_count(); ++v) {
        double sum = 0.0;
        std::set<int> used;
        for (int k = 0; k < 4; ++k) {
            const float w = skin.weights.weights[v * 4 + k];
            const int j = skin.weights.bones[v * 4 + k];
            sum += w;
            if (w == 0.0f) ASSERT_EQ(j, 0) << "vertex " << v;
            else ASSERT_TRUE(used.insert(j).second) << "vertex " << v;
        }
        ASSERT_NEAR(sum, 1.0, 1e-6) << "vertex " << v;
    }
    // The project rides in asset.extras.rigstudio.
    ASSERT_TRUE(m.asset.extras.Has("rigstudio"));
    EXPECT_EQ(m.asset.extras.Get("rigstudio").Get("template").Get<std::string>(), "biped");
}

TEST(GltfExport, SkinningFromTheFileMatchesRigStudiosOwnInAPose) {
    for (const char* sample : {"biped", "quadruped"}) {
        SCOPED_TRACE(sample);
        const Character c = character(sample);
        NamedPose named;
        if (std::string(sample) == "biped") {
            named = action_pose(c.rig.height);
        } else {  // every control of the quadruped turned
            RigPose p = rest_pose(c.rig);
            for (auto& ch : p.channels) ch.rotate = {8.0f, -6.0f, 12.0f};
            named = capture_pose(c.rig, p);
        }
        const RigPose pose = resolve_pose(c.rig, named, "test");
        const std::string out = test::temp_dir() + "/posed.glb";
        const ExportReport report = export_scene(c.scene, c.rig, pose, c.weights, {}, out);
        EXPECT_TRUE(report.flags.empty()) << report.flags.front();  // in particular: no joint carries scale
        const std::vector<glm::vec3> ours = skin_positions(c.weights, rig_skin_matrices(c.rig, pose), c.scene.mesh.positions);
        const float moved = max_distance(ours, c.scene.mesh.positions);
        EXPECT_GT(moved, 0.1f * c.rig.height);  // the pose is far from rest
        EXPECT_LT(max_distance(file_skinned(out), ours), 1e-5f * c.rig.height);
    }
}

TEST(GltfExport, StretchTravelsAsTranslation) {
    const Character c = character("biped");
    const RigPose pose = resolve_pose(c.rig, action_pose(c.rig.height), "test");
    const std::string out = test::temp_dir() + "/stretched.glb";
    export_scene(c.scene, c.rig, pose, c.weights, {}, out);
    const GltfSkin skin = read_gltf_skin(out);
    // The wrist's offset from the elbow, longer than at rest: the arm is stretched by translation.
    const auto at = [&](const std::string& name) {
        return int(std::find(skin.names.begin(), skin.names.end(), name) - skin.names.begin());
    };
    const int wrist = at("L_wrist_jnt");
    ASSERT_LT(wrist, int(skin.names.size()));
    const Skeleton& s = c.rig.skeleton;
    const float rest_length = glm::distance(s.joints[s.find("L_wrist_jnt")].position(), s.joints[s.find("L_elbow_jnt")].position());
    const glm::vec3 t = skin.nodes[wrist].translation;
    EXPECT_GT(glm::length(t), 1.05f * rest_length);
    for (const GltfJointPose& p : skin.nodes) EXPECT_EQ(p.scale, glm::vec3(1.0f));
}

TEST(GltfExport, RestGivesIdentitySkinning) {
    const Character c = character("quadruped");
    RigPose pose = rest_pose(c.rig);
    for (auto& ch : pose.channels) ch.rotate = {30.0f, 0.0f, 0.0f};  // the current pose, which --rest leaves out
    ExportOptions options;
    options.rest = true;
    const std::string out = test::temp_dir() + "/rest.glb";
    const ExportReport report = export_scene(c.scene, c.rig, pose, c.weights, options, out);
    EXPECT_TRUE(report.rest_pose);
    EXPECT_LT(max_distance(file_skinned(out), c.scene.mesh.positions), 1e-5f * c.rig.height);
}

TEST(GltfExport, LibraryPosesBecomeOneKeyAnimationsThatSkinLikeRigStudio) {
    Character c = character("biped", 8);
    const NamedPose action = action_pose(c.rig.height);
    NamedPose wave;
    set_control(wave, "R_shoulderFk_ctrl", {}, {0, 0, -70});
    set_control(wave, "R_elbowFk_ctrl", {}, {0, 0, 90});
    c.scene.project.library = {{"action", action, ""}, {"wave", wave, "PNG"}};
    ExportOptions options;
    options.poses_as_animations = true;
    options.influences = 8;
    const std::string out = test::temp_dir() + "/clips.gltf";  // text glTF, buffer as a data URI
    const ExportReport report = export_scene(c.scene, c.rig, rest_pose(c.rig), c.weights, options, out);
    EXPECT_EQ(report.clips, (std::vector<std::string>{"action", "wave"}));
    const GltfSkin skin = read_gltf_skin(out);
    EXPECT_EQ(skin.weights.slots, 8);
    ASSERT_EQ(skin.clips.size(), 2u);
    for (const GltfClip& clip : skin.clips) {
        SCOPED_TRACE(clip.name);
        const RigPose pose = resolve_pose(c.rig, clip.name == "action" ? action : wave, "test");
        const std::vector<glm::vec3> ours = skin_positions(c.weights, rig_skin_matrices(c.rig, pose), c.scene.mesh.positions);
        EXPECT_LT(max_distance(file_skinned(out, &clip.joints), ours), 1e-5f * c.rig.height);
    }
    const tinygltf::Model m = load_raw(out);
    ASSERT_EQ(m.animations.size(), 2u);
    EXPECT_EQ(m.animations[0].channels.size(), 2 * skin.names.size());  // translation and rotation of every joint
    EXPECT_EQ(m.animations[0].samplers[0].interpolation, "STEP");
    EXPECT_EQ(m.buffers.size(), 1u);  // one self-contained file
}

TEST(GltfExport, ReopeningAnExportRestoresTheWidgetsAndRebuildsTheSameRig) {
    Scene scene = open_scene(bundled_sample("quadruped"));
    // Widgets moved away from the template, so restoring them is not placing it again.
    for (Widget& w : scene.project.widgets.widgets) w.position += glm::vec3(0.0f, 0.013f, 0.007f);
    const Rig rig = build_scene_rig(scene).result.rig;
    RigPose pose = rest_pose(rig);
    pose.channels[rig.find_control("C_head_ctrl")].rotate = {10.0f, 20.0f, 0.0f};
    scene.project.library = {{"look", capture_pose(rig, pose), "thumbnail bytes"}};
    const std::string out = test::temp_dir() + "/reopen.glb";
    export_scene(scene, rig, pose, bind_skin(scene.mesh, rig.skeleton), {}, out);

    const Scene back = open_scene(out);
    EXPECT_EQ(back.project.template_name, "quadruped");
    EXPECT_EQ(back.project.mesh_path, out);  // the export is its own mesh
    ASSERT_EQ(back.project.widgets.size(), scene.project.widgets.size());
    for (size_t i = 0; i < scene.project.widgets.size(); ++i) {
        const Widget &a = scene.project.widgets.widgets[i], &b = back.project.widgets.widgets[i];
        EXPECT_EQ(b.def.name, a.def.name);
        EXPECT_EQ(b.def.parent, a.def.parent);
        EXPECT_EQ(b.def.mirror, a.def.mirror);
        EXPECT_EQ(b.position, a.position) << a.def.name;  // exactly
    }
    EXPECT_EQ(back.mesh.positions, scene.mesh.positions);
    EXPECT_EQ(back.mesh.indices, scene.mesh.indices);
    ASSERT_EQ(back.project.library.size(), 1u);
    EXPECT_EQ(back.project.library[0].name, "look");
    EXPECT_EQ(back.project.library[0].thumbnail_png, "thumbnail bytes");
    EXPECT_EQ(back.project.pose.controls.at("C_head_ctrl").rotate, glm::vec3(10.0f, 20.0f, 0.0f));

    const Rig again = build_scene_rig(back).result.rig;
    ASSERT_EQ(again.skeleton.joints.size(), rig.skeleton.joints.size());
    for (size_t j = 0; j < rig.skeleton.joints.size(); ++j) {
        EXPECT_EQ(again.skeleton.joints[j].name, rig.skeleton.joints[j].name);
        EXPECT_EQ(again.skeleton.joints[j].parent, rig.skeleton.joints[j].parent);
        EXPECT_EQ(again.skeleton.joints[j].rest, rig.skeleton.joints[j].rest) << rig.skeleton.joints[j].name;  // bit for bit
    }
    EXPECT_EQ(again.controls.size(), rig.controls.size());
    EXPECT_EQ(again.steps.size(), rig.steps.size());
}

TEST(GltfExport, PlainMeshesStillPlaceTheTemplate) {
    // A glTF without RigStudio's extras (the bundled sample) opens as a mesh: template placed.
    const Scene scene = open_scene(bundled_sample("biped"));
    EXPECT_TRUE(read_gltf_project_extras(bundled_sample("biped")).empty());
    EXPECT_EQ(scene.project.template_name, "biped");
    EXPECT_EQ(scene.project.widgets.size(), 76u);
}

TEST(GltfExport, ReportSaysWhatTravelsWhatStaysAndFlagsProblems) {
    const Character c = character("biped", 8);
    const std::string out = test::temp_dir() + "/report.glb";
    const ExportReport plain = plan_export(c.scene, c.rig, rest_pose(c.rig), c.weights, {}, out);
    EXPECT_FALSE(fs::exists(out));  // planning writes nothing
    EXPECT_EQ(plain.vertices, c.scene.mesh.vertex_count());
    EXPECT_EQ(plain.joints, 60u);
    EXPECT_EQ(plain.controls, c.rig.controls.size());
    EXPECT_EQ(plain.attributes, c.rig.attributes.size());
    EXPECT_EQ(plain.solvers, 6u);  // four two-bone IKs and the spine's and neck's spline IKs
    EXPECT_GT(plain.driven_curves, 100u);
    EXPECT_EQ(plain.widgets, 76u);
    // 8-slot weights written with 4: the vertices that lose influences are flagged.
    size_t beyond_four = 0;
    for (size_t v = 0; v < c.weights.vertex_count(); ++v) beyond_four += c.weights.weights[v * 8 + 4] > 0.0f;
    ASSERT_GT(beyond_four, 0u);
    ASSERT_EQ(plain.flags.size(), 1u);
    EXPECT_EQ(plain.flags[0].find(std::to_string(beyond_four) + " vertices had more than 4 influences"), 0u) << plain.flags[0];
    // With 8: no pruning, but a flag for engines that read only JOINTS_0.
    ExportOptions eight;
    eight.influences = 8;
    const ExportReport wide = plan_export(c.scene, c.rig, rest_pose(c.rig), c.weights, eight, out);
    ASSERT_EQ(wide.flags.size(), 1u);
    EXPECT_NE(wide.flags[0].find("JOINTS_1"), std::string::npos) << wide.flags[0];
    const std::vector<std::string> lines = export_report_lines(wide);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0].find("travels: the mesh (" + std::to_string(c.scene.mesh.vertex_count()) + " vertices"), 0u) << lines[0];
    EXPECT_NE(lines[0].find("60 deform joints"), std::string::npos) << lines[0];
    EXPECT_EQ(lines[1].find("stays in RigStudio: " + std::to_string(c.rig.controls.size()) + " controls"), 0u) << lines[1];
    EXPECT_EQ(lines[2].find("flag: "), 0u);
    EXPECT_EQ(export_report_json(wide)["travels"]["joints"], 60);
}

TEST(GltfExport, UnweightedVerticesGoToTheRootAndAreFlagged) {
    Character c = character("quadruped");
    for (int k = 0; k < 4; ++k) c.weights.weights[7 * 4 + k] = 0.0f;  // vertex 7 loses every weight
    const std::string out = test::temp_dir() + "/zero.glb";
    const ExportReport report = export_scene(c.scene, c.rig, rest_pose(c.rig), c.weights, {}, out);
    ASSERT_EQ(report.flags.size(), 1u);
    EXPECT_EQ(report.flags[0].find("1 vertices had no weight"), 0u) << report.flags[0];
    const GltfSkin skin = read_gltf_skin(out);
    EXPECT_EQ(skin.weights.bones[7 * 4], 0);
    EXPECT_EQ(skin.weights.weights[7 * 4], 1.0f);
}

TEST(GltfExport, ExportWeightsMergeNonExportedJointsIntoTheirDeformParent) {
    Skeleton s;
    s.joints = {{"C_a_jnt", "", "", Side::Center, -1}, {"C_b_jnt", "", "", Side::Center, 0}, {"C_tip_jnt", "", "", Side::Center, 1}};
    s.joints[2].deform = false;
    const ExportSkeleton e = export_skeleton(s);
    EXPECT_EQ(e.joints, (std::vector<int>{0, 1}));
    EXPECT_EQ(e.exported, (std::vector<int>{0, 1, 1}));
    SkinWeights w;
    w.slots = 4;
    w.bones = {1, 2, 0, 0};  // b 0.5, tip 0.25 (goes to b), a 0.25
    w.weights = {0.5f, 0.25f, 0.25f, 0.0f};
    const ExportWeights out = export_weights(w, e, 4);
    EXPECT_EQ(out.moved_vertices, 1u);
    EXPECT_EQ(out.weights.bones, (std::vector<uint16_t>{1, 0, 0, 0}));
    EXPECT_EQ(out.weights.weights, (std::vector<float>{0.75f, 0.25f, 0.0f, 0.0f}));
}

TEST(GltfExport, FailuresLeaveNoFileBehind) {
    const Character c = character("quadruped");
    const RigPose rest = rest_pose(c.rig);
    const std::string dir = test::temp_dir();
    // A missing directory: an error naming the file, nothing created.
    const std::string missing = dir + "/no/such/dir/out.glb";
    try {
        export_scene(c.scene, c.rig, rest, c.weights, {}, missing);
        FAIL() << "exported into a missing directory";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find(missing + ": "), 0u) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir + "/no"));
    // Not .glb, .gltf or .fbx.
    EXPECT_THROW(export_scene(c.scene, c.rig, rest, c.weights, {}, dir + "/out.obj"), InputError);
    // Weights of another mesh: refused before anything is written; an old file stays as it was.
    const std::string old = dir + "/old.glb";
    test::write_file(old, "old bytes");
    SkinWeights wrong = c.weights;
    wrong.weights.resize(wrong.weights.size() - 4);
    wrong.bones.resize(wrong.bones.size() - 4);
    EXPECT_THROW(export_scene(c.scene, c.rig, rest, wrong, {}, old), InputError);
    EXPECT_EQ(test::read_file(old), "old bytes");
    // The output is a directory: the rename fails, the directory stays, no temporary is left.
    const std::string taken = dir + "/taken.glb";
    fs::create_directories(taken + "/inside");
    EXPECT_THROW(export_scene(c.scene, c.rig, rest, c.weights, {}, taken), InputError);
    EXPECT_TRUE(fs::is_directory(taken + "/inside"));
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
    EXPECT_EQ(files, 1u);  // only old.glb
}

TEST(GltfExport, MoreThan256JointsUseUnsignedShortsAndAreFlagged) {
    // A chain of 300 joints along X and a strip of quads skinned one vertex pair per joint.
    Rig rig;
    const int n = 300;
    for (int j = 0; j < n; ++j) {
        Joint joint;
        joint.name = "C_chain" + std::to_string(j) + "_jnt";
        joint.parent = j - 1;
        joint.rest = glm::translate(glm::mat4(1.0f), glm::vec3(0.01f * j, 0.0f, 0.0f));
        rig.skeleton.joints.push_back(joint);
    }
    Scene scene;
    scene.project.template_name = "chain";
    for (int j = 0; j < n; ++j) {
        scene.mesh.positions.push_back({0.01f * j, 0.0f, 0.0f});
        scene.mesh.positions.push_back({0.01f * j, 0.01f, 0.0f});
    }
    for (uint32_t j = 0; j + 1 < uint32_t(n); ++j)
        scene.mesh.indices.insert(scene.mesh.indices.end(), {2 * j, 2 * j + 2, 2 * j + 1, 2 * j + 1, 2 * j + 2, 2 * j + 3});
    scene.mesh.normals.assign(scene.mesh.positions.size(), glm::vec3(0, 0, 1));
    SkinWeights w;
    w.slots = 4;
    for (int v = 0; v < 2 * n; ++v) {
        w.bones.insert(w.bones.end(), {uint16_t(v / 2), 0, 0, 0});
        w.weights.insert(w.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
    ExportOptions options;
    options.rest = true;
    const std::string out = test::temp_dir() + "/chain.glb";
    const ExportReport report = export_scene(scene, rig, rest_pose(rig), w, options, out);
    ASSERT_EQ(report.flags.size(), 1u);
    EXPECT_EQ(report.flags[0].find("300 joints: more than 256"), 0u) << report.flags[0];
    const tinygltf::Model m = load_raw(out);
    EXPECT_EQ(m.accessors[m.meshes[0].primitives[0].attributes.at("JOINTS_0")].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    const GltfSkin skin = read_gltf_skin(out);
    ASSERT_EQ(skin.weights.vertex_count(), size_t(2 * n));
    for (int v = 0; v < 2 * n; ++v) ASSERT_EQ(skin.weights.bones[v * 4], v / 2);
    EXPECT_LT(max_distance(file_skinned(out), scene.mesh.positions), 1e-5f);
    RS_EXPECT_VALID_GLTF(out);
}
