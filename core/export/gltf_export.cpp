#include "core/export/gltf_export.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/export/gltf_animation.h"
#include "core/export/gltf_builder.h"
#include "core/export/gltf_mesh.h"

#include <filesystem>
#include <sstream>

namespace rs {

namespace {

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
    for (const BakedClip& clip : c.clips) {
        std::vector<float> t, r;
        for (const JointTransform& j : clip.frames[0].local) {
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
            for (int k = 0; k < 2; ++k) add_channel(anim, input, outputs[k], int(1 + e), paths[k], "STEP");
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

ExportReport plan_gltf_export(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    return prepare_export(input, options, path).report;
}

ExportReport write_gltf_export(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    ExportContent c = prepare_export(input, options, path);
    tinygltf::Model model = build_model(input.mesh, c);
    add_baked_animations(model, input.baked);
    const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, !binary, binary)) throw InputError(path, "glTF serialisation failed");
    const std::string bytes = stream.str();
    write_file_atomic(path, bytes);
    c.report.bytes = bytes.size();
    return c.report;
}

}  // namespace rs
