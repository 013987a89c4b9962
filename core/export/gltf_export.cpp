#include "core/export/gltf_export.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/export/export_skeleton.h"
#include "core/export/export_weights.h"
#include "core/export/gltf_animation.h"
#include "core/export/gltf_builder.h"
#include "core/export/gltf_mesh.h"
#include "core/pose/named_pose.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_skinning.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace rs {

namespace {

constexpr double kScaleTolerance = 1e-4;  // relative scale or shear we call "no scale"

struct Clip {
    std::string name;
    LocalPose pose;
};

// Everything the file will hold, computed before anything is written.
struct ExportContent {
    ExportSkeleton skeleton;
    LocalPose nodes;  // the pose on the joint nodes
    std::vector<glm::dmat4> inverse_binds;
    ExportWeights weights;
    std::vector<Clip> clips;
    json project;  // asset.extras.rigstudio
    ExportReport report;
};

bool ends_with(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

std::vector<glm::mat4> posed_world(const Rig& rig, const RigPose& pose) {
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    std::vector<glm::mat4> world(rig.skeleton.joints.size());
    joint_worlds(rig, state, world);
    return world;
}

std::vector<glm::mat4> rest_world(const Skeleton& skeleton) {
    std::vector<glm::mat4> world;
    for (const Joint& j : skeleton.joints) world.push_back(j.rest);
    return world;
}

void check_inputs(const ExportInput& in, const ExportOptions& options, const std::string& path) {
    const Mesh& mesh = in.mesh;
    const Rig& rig = in.rig;
    const RigPose& pose = in.pose;
    const SkinWeights& weights = in.weights;
    if (!is_export_path(path)) throw InputError(path, "an export is written as .glb or .gltf");
    if (options.influences != 4 && options.influences != 8) throw InputError(path, "influences must be 4 or 8");
    if (weights.vertex_count() != mesh.vertex_count())
        throw InputError(path, "the skin weights are for " + std::to_string(weights.vertex_count()) + " vertices, the mesh has " +
                                   std::to_string(mesh.vertex_count()));
    if (pose.channels.size() != rig.controls.size() || pose.attributes.size() != rig.attributes.size())
        throw InputError(path, "the pose was made for another rig");
}

void count_what_stays(const ExportInput& in, ExportReport& r) {
    const Rig& rig = in.rig;
    r.controls = rig.controls.size();
    r.attributes = rig.attributes.size();
    for (const RigStep& step : rig.steps) {
        if (const auto* custom = std::get_if<CustomStep>(&step)) {  // counted by the label it carries
            ++(custom->report == StepReport::Solver ? r.solvers : custom->report == StepReport::DrivenCurve ? r.driven_curves : r.constraints);
            continue;
        }
        if (std::holds_alternative<TwoBoneIkStep>(step) || std::holds_alternative<SplineIkStep>(step)) ++r.solvers;
        else if (std::holds_alternative<DrivenStep>(step)) ++r.driven_curves;
        else if (!std::holds_alternative<FkStep>(step)) ++r.constraints;  // follow, blend, twist, space
    }
    r.library_poses = in.library.size();
    r.widgets = in.widgets;
}

void flag_scale(const LocalPose& pose, const std::string& what, std::vector<std::string>& flags) {
    if (pose.max_scale_error <= kScaleTolerance) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g%%", 100.0 * pose.max_scale_error);
    flags.push_back(what + ": joint " + pose.worst_joint + " carries scale or shear (up to " + buf +
                    "), which engines mishandle; only its translation and rotation were written");
}

void flag_weights(const ExportContent& c, const ExportOptions& options, std::vector<std::string>& flags) {
    const ExportWeights& w = c.weights;
    if (w.pruned_vertices)
        flags.push_back(std::to_string(w.pruned_vertices) + " vertices had more than " + std::to_string(options.influences) +
                        " influences: the smallest were dropped and the rest renormalised" +
                        (options.influences == 4 ? " (choose 8 influences to keep them)" : ""));
    if (w.unweighted_vertices)
        flags.push_back(std::to_string(w.unweighted_vertices) + " vertices had no weight: bound fully to the root joint " +
                        c.skeleton.names[0]);
    if (w.moved_vertices)
        flags.push_back(std::to_string(w.moved_vertices) + " vertices had weight on joints that are not exported: moved to their deform parents");
    if (options.influences == 8) {
        size_t beyond_four = 0;
        for (size_t v = 0; v < w.weights.vertex_count(); ++v) beyond_four += w.weights.weights[v * 8 + 4] > 0.0f;
        if (beyond_four)
            flags.push_back(std::to_string(beyond_four) + " vertices use more than 4 influences (JOINTS_1/WEIGHTS_1): three.js and "
                            "some engines read only the first 4 (in Unity set Skin Weights to Unlimited)");
    }
    if (c.skeleton.joints.size() > 256)
        flags.push_back(std::to_string(c.skeleton.joints.size()) + " joints: more than 256, beyond what some engines skin in one mesh");
}

ExportContent prepare(const ExportInput& in, const ExportOptions& options, const std::string& path) {
    check_inputs(in, options, path);
    const Rig& rig = in.rig;
    const RigPose& pose = in.pose;
    ExportContent c;
    try {
        c.skeleton = export_skeleton(rig.skeleton);
    } catch (const std::invalid_argument& e) {
        throw InputError(path, e.what());
    }
    c.nodes = local_pose(c.skeleton, options.rest ? rest_world(rig.skeleton) : posed_world(rig, pose));
    c.inverse_binds = export_inverse_binds(c.skeleton, rig.skeleton);
    c.weights = export_weights(in.weights, c.skeleton, options.influences);
    c.project = in.extras;

    ExportReport& r = c.report;
    if (options.poses_as_animations) {
        for (const LibraryPose& saved : in.library) {
            try {
                c.clips.push_back({saved.name, local_pose(c.skeleton, posed_world(rig, resolve_pose(rig, saved.pose, path)))});
                r.clips.push_back(saved.name);
                flag_scale(c.clips.back().pose, "pose '" + saved.name + "'", r.flags);
            } catch (const InputError& e) {
                r.flags.push_back("saved pose '" + saved.name + "' does not fit this rig and was left out (" + e.what() + ")");
            }
        }
    }
    r.path = path;
    const Mesh& mesh = in.mesh;
    r.vertices = mesh.vertex_count();
    r.triangles = mesh.triangle_count();
    r.primitives = std::max<size_t>(1, mesh.primitives.size());
    r.materials = mesh.materials.size();
    r.textures = mesh.textures.size();
    r.joints = c.skeleton.joints.size();
    r.influences = options.influences;
    r.rest_pose = options.rest;
    count_what_stays(in, r);
    flag_scale(c.nodes, options.rest ? "the rest pose" : "the current pose", r.flags);
    flag_weights(c, options, r.flags);
    return c;
}

// ---- the glTF model ---------------------------------------------------------------------------
// Node 0 holds the mesh (at the scene root, no transform, as glTF wants for skinned meshes);
// node 1 + e is exported joint e.

std::vector<double> dvec(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// JOINTS_n / WEIGHTS_n for slots 4n..4n+3: joints as unsigned bytes up to 256 joints, else
// unsigned shorts; weights as floats.
void add_skin_attributes(GltfBuilder& gltf, const SkinWeights& w, size_t joint_count, std::map<std::string, int>& attributes) {
    const size_t n = w.vertex_count();
    for (int set = 0; set * 4 < w.slots; ++set) {
        std::vector<float> weights(n * 4);
        std::vector<uint16_t> joints(n * 4);
        for (size_t v = 0; v < n; ++v)
            for (int k = 0; k < 4; ++k) {
                weights[v * 4 + k] = w.weights[v * w.slots + set * 4 + k];
                joints[v * 4 + k] = w.bones[v * w.slots + set * 4 + k];
            }
        const std::string suffix = "_" + std::to_string(set);
        if (joint_count <= 256) {
            const std::vector<uint8_t> small(joints.begin(), joints.end());
            attributes["JOINTS" + suffix] = gltf.add_array(small, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
        } else {
            attributes["JOINTS" + suffix] = gltf.add_array(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
        }
        attributes["WEIGHTS" + suffix] = gltf.add_array(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
}

void add_mesh(GltfBuilder& gltf, const Mesh& mesh, const ExportContent& c) {
    std::map<std::string, int> skin;
    add_skin_attributes(gltf, c.weights.weights, c.skeleton.joints.size(), skin);
    add_gltf_mesh(gltf, mesh, gltf.model().nodes[0].name, skin);
}

void set_transform(tinygltf::Node& node, const JointTransform& t) {
    node.translation = dvec(t.translation);
    node.rotation = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
    node.scale = {1.0, 1.0, 1.0};
}

void add_skeleton(GltfBuilder& gltf, const ExportContent& c) {
    tinygltf::Model& model = gltf.model();
    const ExportSkeleton& s = c.skeleton;
    tinygltf::Skin skin;
    skin.name = "skeleton";
    for (size_t e = 0; e < s.joints.size(); ++e) {
        tinygltf::Node node;
        node.name = s.names[e];
        set_transform(node, c.nodes.local[e]);
        model.nodes.push_back(node);
        if (s.parents[e] >= 0) model.nodes[1 + s.parents[e]].children.push_back(int(1 + e));
        skin.joints.push_back(int(1 + e));
    }
    skin.skeleton = 1;  // the one root
    std::vector<float> ibm;
    for (const glm::dmat4& m : c.inverse_binds)
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) ibm.push_back(float(m[col][row]));  // column-major, as glTF
    skin.inverseBindMatrices = gltf.add_array(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 0);
    model.skins.push_back(skin);
    model.nodes[0].skin = 0;
}

// One animation per clip, one STEP key at time 0 per joint's translation and rotation.
void add_animations(GltfBuilder& gltf, const ExportContent& c) {
    if (c.clips.empty()) return;
    tinygltf::Model& model = gltf.model();
    const std::vector<float> time{0.0f};
    const int input = gltf.add_array(time, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0);
    model.accessors[input].minValues = {0.0};
    model.accessors[input].maxValues = {0.0};
    const size_t n = c.skeleton.joints.size();
    for (const Clip& clip : c.clips) {
        std::vector<float> t, r;
        for (const JointTransform& j : clip.pose.local) {
            t.insert(t.end(), {float(j.translation.x), float(j.translation.y), float(j.translation.z)});
            r.insert(r.end(), {float(j.rotation.x), float(j.rotation.y), float(j.rotation.z), float(j.rotation.w)});
        }
        const int tview = gltf.add_view(t.data(), t.size() * 4, 0), rview = gltf.add_view(r.data(), r.size() * 4, 0);
        tinygltf::Animation anim;
        anim.name = clip.name;
        for (size_t e = 0; e < n; ++e) {
            const int outputs[2] = {gltf.add_accessor(tview, e * 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 1),
                                    gltf.add_accessor(rview, e * 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 1)};
            const char* paths[2] = {"translation", "rotation"};
            for (int k = 0; k < 2; ++k) {
                tinygltf::AnimationSampler sampler;
                sampler.input = input;
                sampler.output = outputs[k];
                sampler.interpolation = "STEP";
                anim.samplers.push_back(sampler);
                tinygltf::AnimationChannel channel;
                channel.sampler = int(anim.samplers.size()) - 1;
                channel.target_node = int(1 + e);
                channel.target_path = paths[k];
                anim.channels.push_back(channel);
            }
        }
        model.animations.push_back(anim);
    }
}

tinygltf::Model build_model(const Mesh& mesh, const ExportContent& c) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "RigStudio " RIGSTUDIO_VERSION;
    tinygltf::Value::Object extras;
    extras.emplace("rigstudio", gltf_value(c.project));
    model.asset.extras = tinygltf::Value(std::move(extras));
    GltfBuilder gltf(model);

    tinygltf::Node body;
    const std::string stem = std::filesystem::path(mesh.source).stem().string();
    body.name = stem.empty() ? "body" : stem;
    body.mesh = 0;
    model.nodes.push_back(body);
    add_mesh(gltf, mesh, c);
    add_skeleton(gltf, c);
    add_animations(gltf, c);

    tinygltf::Scene root;
    root.name = body.name;
    root.nodes = {0, 1};
    model.scenes.push_back(root);
    model.defaultScene = 0;
    return model;
}

}  // namespace

bool is_export_path(const std::string& path) { return ends_with(path, ".glb") || ends_with(path, ".gltf"); }

ExportReport plan_gltf_export(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    ExportReport report = prepare(input, options, path).report;
    report_baked_clips(input.baked, report);
    return report;
}

ExportReport write_gltf_export(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    ExportContent c = prepare(input, options, path);
    tinygltf::Model model = build_model(input.mesh, c);
    add_baked_animations(model, input.baked);
    report_baked_clips(input.baked, c.report);
    const bool binary = ends_with(path, ".glb");
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, !binary, binary)) throw InputError(path, "glTF serialisation failed");
    const std::string bytes = stream.str();
    write_file_atomic(path, bytes);
    c.report.bytes = bytes.size();
    return c.report;
}

}  // namespace rs
