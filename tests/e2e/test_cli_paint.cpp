// Painted weights on the command line: `build --weights` makes a weights file (the layout of
// `rigstudio weights --out`) the project's painted weights, `export` of that project carries
// them into the glTF (validator clean), and reopening the export keeps them; a bad weights
// file is one line naming it, exit 1, nothing written.
#include "core/document/document.h"
#include "core/io/gltf_load.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"
#include "core/skin/weights_files.h"
#include "support/gltf_validator.h"
#include "support/test_support.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

namespace fs = std::filesystem;
using namespace rs;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

// The biped's automatic weights with every vertex of the upper left chest given wholly to
// L_clavicle_jnt, written as a weights file; returns the weights by joint name.
struct PaintedFile {
    std::string path;
    std::vector<std::vector<std::pair<std::string, float>>> by_name;
    size_t painted = 0;
};

PaintedFile painted_weights_file(const std::string& dir) {
    const Scene scene = open_scene(bundled_sample("biped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    SkinWeights w = bind_skin(scene.mesh, rig.skeleton);
    int clavicle = -1;
    for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
        if (rig.skeleton.joints[j].name == "L_clavicle_jnt") clavicle = int(j);
    EXPECT_GE(clavicle, 0);
    PaintedFile out;
    const Bounds b = scene.bounds;
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        const glm::vec3 p = scene.mesh.positions[v];
        if (p.x < 0.03f || p.x > 0.12f || p.y < b.min.y + 0.68f * b.size().y || p.y > b.min.y + 0.75f * b.size().y) continue;
        for (int s = 0; s < 4; ++s) w.bones[v * 4 + size_t(s)] = 0, w.weights[v * 4 + size_t(s)] = 0.0f;
        w.bones[v * 4] = uint16_t(clavicle), w.weights[v * 4] = 1.0f;
        ++out.painted;
    }
    out.path = dir + "/painted.weights.json";
    save_weights_file(out.path, skeleton_bones(rig.skeleton), w, scene.mesh.positions);
    out.by_name = load_weights_by_name(out.path);
    return out;
}

// The largest difference between two per-vertex weight lists by name.
float worst_difference(const std::vector<std::vector<std::pair<std::string, float>>>& a,
                       const std::vector<std::vector<std::pair<std::string, float>>>& b) {
    if (a.size() != b.size()) return 1e9f;
    float worst = 0.0f;
    for (size_t v = 0; v < a.size(); ++v) {
        std::map<std::string, float> d;
        for (const auto& [n, w] : a[v]) d[n] += w;
        for (const auto& [n, w] : b[v]) d[n] -= w;
        for (const auto& [n, x] : d) worst = std::max(worst, std::abs(x));
    }
    return worst;
}

std::vector<std::vector<std::pair<std::string, float>>> gltf_by_name(const GltfSkin& skin) {
    std::vector<std::vector<std::pair<std::string, float>>> out(skin.weights.vertex_count());
    for (size_t v = 0; v < out.size(); ++v)
        for (int s = 0; s < skin.weights.slots; ++s)
            if (const float w = skin.weights.weights[v * size_t(skin.weights.slots) + size_t(s)]; w > 0.0f)
                out[v].emplace_back(skin.names[skin.weights.bones[v * size_t(skin.weights.slots) + size_t(s)]], w);
    return out;
}

}  // namespace

TEST(CliPaint, BuildTakesAWeightsFileAndTheProjectsExportCarriesItAndReopensWithIt) {
    const std::string dir = test::temp_dir();
    const PaintedFile file = painted_weights_file(dir);
    ASSERT_GT(file.painted, 50u);
    const std::string project = dir + "/biped.rig.json", out = dir + "/biped.glb";
    auto r = test::run_rigstudio("build " + q(bundled_sample("biped")) + " --weights " + q(file.path) + " --save " + q(project));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Project saved = load_project(project);
    ASSERT_TRUE(saved.painted.has_value());
    EXPECT_FALSE(saved.painted->whole);  // only the changed vertices (and a few the pruning rounds)
    EXPECT_GE(saved.painted->vertices.size(), file.painted);
    EXPECT_LT(saved.painted->vertices.size(), 2 * file.painted);

    r = test::run_rigstudio("export " + q(project) + " --out " + q(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    RS_EXPECT_VALID_GLTF(out);
    EXPECT_LT(worst_difference(gltf_by_name(read_gltf_skin(out)), file.by_name), 1e-6f);

    // Reopened in the app's document: the painted weights come back over the automatic ones.
    Document d;
    ASSERT_TRUE(d.open(out)) << d.status();
    ASSERT_TRUE(d.scene().project.painted.has_value());
    ASSERT_TRUE(d.build_rig()) << d.status();
    for (int i = 0; i < 6000 && d.weights_job(); ++i) {
        d.poll_weights();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(d.weights().has_value());
    EXPECT_LT(worst_difference(weights_by_name(skeleton_bones(d.rig()->skeleton), *d.weights()), file.by_name), 1e-6f);

    // export --weights on the mesh itself gives the same weights.
    r = test::run_rigstudio("export " + q(bundled_sample("biped")) + " --weights " + q(file.path) + " --out " + q(dir + "/direct.glb"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_LT(worst_difference(gltf_by_name(read_gltf_skin(dir + "/direct.glb")), file.by_name), 1e-6f);
}

TEST(CliPaint, ABadWeightsFileIsOneLineNamingItAndNothingIsWritten) {
    const std::string dir = test::temp_dir();
    const std::string out = dir + "/out.glb";
    struct Case {
        std::string name, text, says;
    };
    const std::vector<Case> cases = {
        {"broken.json", "{\"bones\": [", "broken.json"},
        {"short.json", R"({"bones": ["C_hips_jnt"], "vertex_order": "original", "weights": [[[0, 1]]]})", "weights for 1 vertices, but the mesh has 18972"},
        {"alien.json", "", "bone 'mixamorig:Hips' is not a joint"},
    };
    for (const Case& c : cases) {
        std::string text = c.text;
        if (text.empty()) {  // the right vertex count, bones named as another rig's
            text = R"({"bones": ["mixamorig:Hips"], "vertex_order": "original", "weights": [)";
            for (int v = 0; v < 18972; ++v) text += v ? ",[[0,1]]" : "[[0,1]]";
            text += "]}";
        }
        test::write_file(dir + "/" + c.name, text);
        for (const std::string command : {"export", "build"}) {
            const auto r = test::run_rigstudio(std::string(command) + " " + q(bundled_sample("biped")) + " --weights " +
                                               q(dir + "/" + c.name) + " --out " + q(out));
            EXPECT_EQ(r.exit_code, 1) << command << " " << c.name;
            // (build prints the guide checks first, one "rigstudio: " line each)
            const size_t at = r.err.find("rigstudio: " + dir + "/" + c.name + ": ");
            ASSERT_NE(at, std::string::npos) << r.err;
            const std::string line = r.err.substr(at);
            EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << r.err;
            EXPECT_NE(line.find(c.says), std::string::npos) << r.err;
            EXPECT_FALSE(fs::exists(out));
        }
    }
}
