// FBX, Collada and the other Assimp formats (core/io/assimp_load.h): units and axes from the
// file's own metadata, --up/--front replacing them, vertex order, UVs, materials, textures, bad
// files; and the characters of ../shared/assets/exchange/ against the .glb they were made from.
#include "core/base/input_error.h"
#include "core/base/json_util.h"
#include "core/io/assimp_skin.h"
#include "core/io/mesh_load.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/exchange_samples.h"
#include "support/fbx_binary.h"
#include "support/test_support.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

using namespace rs;

namespace {

// The hand-written quad's corners in the file, its node's translation added.
const glm::vec3 kQuad[4] = {{0, 0, 5}, {10, 0, 5}, {10, 0, 25}, {0, 0, 25}};

std::string written(const std::string& name, const std::string& bytes) {
    const std::string path = test::temp_dir() + "/" + name;
    test::write_file(path, bytes);
    return path;
}

void expect_positions(const Mesh& mesh, const glm::mat3& file_to_rs) {
    ASSERT_EQ(mesh.vertex_count(), 4u);  // one per corner, in the file's order
    for (int v = 0; v < 4; ++v)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(mesh.positions[v][k], (file_to_rs * kQuad[v])[k], 1e-6f) << "vertex " << v;
}

std::string refusal(const std::string& path, const Axes& axes = {}) {
    try {
        load_mesh(path, axes);
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
        return what.substr(path.size() + 2);
    }
    ADD_FAILURE() << "no error for " << path;
    return "";
}

// Rows as glm wants them: the matrix whose rows are a, b, c.
glm::mat3 rows(glm::vec3 a, glm::vec3 b, glm::vec3 c) { return glm::transpose(glm::mat3(a, b, c)); }

}  // namespace

TEST(AssimpLoad, FbxUnitAndAxesComeFromItsGlobalSettings) {
    // 3ds Max's frame: Z up, facing -Y, in inches (2.54 cm per unit).
    test::FbxGlobals max{2.54, 2, 1, 1, -1, 0, 1};
    const Mesh mesh = load_mesh(written("max.fbx", test::fbx_quad(max)));
    expect_positions(mesh, 0.0254f * rows({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));  // (x, z, -y) in metres
    EXPECT_EQ(mesh.triangle_count(), 2u);
    ASSERT_EQ(mesh.normals.size(), 4u);  // none in the file: computed, facing the file's -Y, now -Z
    EXPECT_NEAR(std::fabs(mesh.normals[0].z), 1.0f, 1e-5f);
    ASSERT_EQ(mesh.uvs.size(), 4u);  // the file's (u, v) with v flipped to glTF's top-left origin
    EXPECT_EQ(mesh.uvs[1], glm::vec2(1.0f, 1.0f));
    EXPECT_EQ(mesh.uvs[2], glm::vec2(1.0f, 0.0f));
    ASSERT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].name, "red");
    EXPECT_EQ(mesh.materials[0].base_color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    ASSERT_EQ(mesh.primitives.size(), 1u);
    EXPECT_EQ(mesh.primitives[0].material, 0);

    // Maya's and Blender's export frame (Y up, facing +Z) in metres: the file as it is.
    const Mesh metres = load_mesh(written("y.fbx", test::fbx_quad({100.0})));
    expect_positions(metres, glm::mat3(1.0f));
}

TEST(AssimpLoad, BinaryFbxReadsAsTheAscii) {
    const Mesh mesh = load_mesh(written("max_bin.fbx", test::fbx_quad_binary({2.54, 2, 1, 1, -1, 0, 1})));
    expect_positions(mesh, 0.0254f * rows({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));
    EXPECT_EQ(mesh.triangle_count(), 2u);
    // Cut inside a record: Assimp's tokenizer names the offset, after the file's name.
    const std::string bin = test::fbx_quad_binary({});
    const std::string cut = refusal(written("cut_bin.fbx", bin.substr(0, bin.size() / 2)));
    EXPECT_EQ(cut.rfind("not a readable FBX file (FBX-", 0), 0u) << cut;
}

TEST(AssimpLoad, UpAndFrontReplaceTheFilesAxesButNotItsUnit) {
    const std::string path = written("max.fbx", test::fbx_quad({2.54, 2, 1, 1, -1, 0, 1}));
    // Saying what the file says gives the same as the file.
    expect_positions(load_mesh(path, Axes{"-Y", "+Z"}), 0.0254f * rows({1, 0, 0}, {0, 0, 1}, {0, -1, 0}));
    // Saying it faces -Z, Y up: the file's raw axes turned half round Y, still in inches.
    expect_positions(load_mesh(path, Axes{"-Z", "+Y"}), 0.0254f * rows({-1, 0, 0}, {0, 1, 0}, {0, 0, -1}));
}

TEST(AssimpLoad, ColladaUnitAndUpAxisAndItsTextureBesideIt) {
    const std::string dir = test::temp_dir();
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "a tiny image, kept encoded";
    test::write_file(dir + "/skin.png", png);
    test::write_file(dir + "/quad.dae", test::collada_quad("0.01", "Z_UP", "skin.png"));
    const Mesh mesh = load_mesh(dir + "/quad.dae");
    const glm::mat3 z_up_cm = 0.01f * rows({1, 0, 0}, {0, 0, 1}, {0, -1, 0});
    expect_positions(mesh, z_up_cm);
    ASSERT_EQ(mesh.uvs.size(), 4u);
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(mesh.uvs[2], glm::vec2(1.0f, 0.0f));
    ASSERT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].name, "red");
    ASSERT_EQ(mesh.textures.size(), 1u);
    EXPECT_EQ(mesh.materials[0].base_color_texture, 0);
    EXPECT_EQ(mesh.textures[0].mime_type, "image/png");
    EXPECT_EQ(std::string(mesh.textures[0].encoded.begin(), mesh.textures[0].encoded.end()), png);
    // --front/--up replace <up_axis> (not <unit>): the file's own words give the same.
    expect_positions(load_mesh(dir + "/quad.dae", Axes{"-Y", "+Z"}), z_up_cm);
    // A Y-up file in metres is taken as it is; its red diffuse is the base colour.
    const Mesh y_up = load_mesh(written("y.dae", test::collada_quad("1", "Y_UP")));
    expect_positions(y_up, glm::mat3(1.0f));
    ASSERT_EQ(y_up.materials.size(), 1u);
    EXPECT_EQ(y_up.materials[0].base_color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_EQ(y_up.materials[0].base_color_texture, -1);
}

TEST(AssimpLoad, BadFilesNameTheFileWithAssimpsReason) {
    const std::string fbx = test::fbx_quad({});
    // Cut mid-file: Assimp's own words come in parentheses after what was not readable.
    const std::string cut = refusal(written("cut.fbx", fbx.substr(0, fbx.find("PolygonVertexIndex"))));
    EXPECT_EQ(cut.rfind("not a readable FBX file (", 0), 0u) << cut;
    EXPECT_GT(cut.size(), std::string("not a readable FBX file ()").size()) << cut;
    const std::string dae = refusal(written("bad.dae", "<COLLADA><library_geometries><geometry"));
    EXPECT_EQ(dae.rfind("not a readable Collada file (", 0), 0u) << dae;
    EXPECT_EQ(refusal(written("empty.fbx", "")), "the file is empty");
    // Metadata that makes no frame.
    EXPECT_EQ(refusal(written("unit.fbx", test::fbx_quad({-1.0}))), "UnitScaleFactor is -1.000000, not a positive number of centimetres");
    EXPECT_EQ(refusal(written("axes.fbx", test::fbx_quad({100.0, 1, 1, 1, 1}))),
              "the file's UpAxis, FrontAxis and CoordAxis are not three different axes");
    EXPECT_EQ(refusal(written("axis.fbx", test::fbx_quad({100.0, 3}))), "UpAxis is 3.000000, not 0, 1 or 2 (X, Y or Z)");
    // A scene with no mesh at all.
    std::string no_mesh = fbx;
    no_mesh.replace(no_mesh.find("\tC: \"OO\",2000,0"), 16, "");
    EXPECT_EQ(refusal(written("nomesh.fbx", no_mesh)), "the file has no vertices");
}

// Assimp 5.2 overflows its stack on deep nesting and loops forever on a <p> list that is not all
// integers (core/io/assimp_precheck.h): such files are refused before it reads them.
TEST(AssimpLoad, WhatAssimpWouldCrashOrHangOnIsRefusedFirst) {
    const int deep = 100000;
    std::string scopes = "; FBX 7.4.0 project file\n";
    for (int i = 0; i < deep; ++i) scopes += "A: {\n";
    EXPECT_EQ(refusal(written("deep.fbx", scopes)), "scopes nested deeper than 256 levels");
    // Binary: each record holds the next; every end offset is the file's end.
    std::string records = std::string("Kaydara FBX Binary  \0\x1a\0", 23) + test::FbxNode::raw(uint32_t(7400));
    const size_t end = records.size() + size_t(deep) * 14;
    for (int i = 0; i < deep; ++i)
        records += test::FbxNode::raw(uint32_t(end)) + test::FbxNode::raw(uint32_t(0)) + test::FbxNode::raw(uint32_t(0)) + "\x01" + "A";
    EXPECT_EQ(refusal(written("deep_bin.fbx", records)), "records nested deeper than 256 levels");
    std::string nodes = test::collada_quad("1", "Y_UP");
    std::string nested;
    for (int i = 0; i < deep; ++i) nested += "<node>";
    nodes.insert(nodes.find("<node id="), nested);
    EXPECT_EQ(refusal(written("deep.dae", nodes)), "XML elements nested deeper than 256 levels");
    // Found by the fuzzer (seed 16, case 788): an index written as a float.
    std::string hang = test::collada_quad("0.01", "Z_UP");
    hang.replace(hang.find("<p>0 0 1"), 8, "<p>0 0 1e300");
    EXPECT_EQ(refusal(written("hang.dae", hang)), "not a readable Collada file (<p> list 1 holds 'e', not an index)");
    // The node tree: an FBX chain of Models (each the child of the one before), a Collada cycle.
    std::string chain = test::fbx_quad({});
    std::string models, links;
    for (int i = 0; i < 2001; ++i) {
        models += "\tModel: " + std::to_string(10000 + i) + ", \"Model::m\", \"Null\" {\n\t}\n";
        links += "\tC: \"OO\"," + std::to_string(10000 + i) + "," + std::to_string(i ? 9999 + i : 0) + "\n";
    }
    chain.insert(chain.find("Objects:  {\n") + 12, models);
    chain.insert(chain.find("Connections:  {\n") + 16, links);
    EXPECT_EQ(refusal(written("chain.fbx", chain)), "more than 2000 Model objects");
    std::string cycle = test::collada_quad("1", "Y_UP");
    cycle.insert(cycle.find("<library_visual_scenes>"), R"(<library_nodes><node id="A"><instance_node url="#B"/></node>
      <node id="B"><node id="C"><instance_node url="#A"/></node></node></library_nodes>)");
    cycle.insert(cycle.find("<instance_geometry"), R"(<instance_node url="#A"/>)");
    EXPECT_EQ(refusal(written("cycle.dae", cycle)), "the node tree instances itself (a cycle of <instance_node>)");
    std::string doubling = test::collada_quad("1", "Y_UP"), library = "<library_nodes><node id=\"L0\"/>";
    for (int i = 1; i <= 30; ++i)  // 2^30 nodes once expanded
        library += "<node id=\"L" + std::to_string(i) + "\"><instance_node url=\"#L" + std::to_string(i - 1) +
                   "\"/><instance_node url=\"#L" + std::to_string(i - 1) + "\"/></node>";
    doubling.insert(doubling.find("<library_visual_scenes>"), library + "</library_nodes>");
    EXPECT_EQ(refusal(written("doubling.dae", doubling)), "the node tree expands to more than a million nodes");
    // Found by the fuzzer (seed 16): a float_array's count lost, its accessor reading past it.
    std::string past = test::collada_quad("1", "Y_UP");
    past.replace(past.find(R"(count="12")"), 10, R"(cou="12")");
    EXPECT_EQ(refusal(written("past.dae", past)), "the accessor of 'pa' reads 12 values, its array has 0");
    // Found by the fuzzer (seed 19): a polygon list whose <vcount> was lost.
    std::string sizes = test::collada_quad("1", "Y_UP");
    sizes.replace(sizes.find("<vcount>4</vcount>"), 18, "");
    EXPECT_EQ(refusal(written("sizes.dae", sizes)), "not a readable Collada file (<p> list 1 is in a <polylist> without a <vcount> before it)");
    // Found by the fuzzer (seed 19): a geometry's Layer without its index.
    std::string layer = test::fbx_quad({});
    layer.replace(layer.find("Layer: 0 {"), 10, "Layer:  {");
    EXPECT_EQ(refusal(written("layer.fbx", layer)), "not a readable FBX file (a Layer has no index)");
    // Binary arrays: Assimp copies the stored bytes into a buffer sized by the element count.
    std::string copied = test::fbx_quad_binary({});
    const size_t vertices = copied.find("Vertices") + 8;  // then 'd', the count, the encoding, the bytes
    copied.replace(vertices + 1, 4, test::FbxNode::raw(uint32_t(2)));
    EXPECT_EQ(refusal(written("copied.fbx", copied)), "not a readable FBX file (an array of 2 elements stores 96 bytes)");
    // Found by the fuzzer in the sanitizer build (seed 16): a count Assimp reserves before reading.
    std::string huge = test::collada_quad("1", "Y_UP");
    huge.replace(huge.find(R"(count="12")"), 10, R"(count="4294967295")");
    EXPECT_EQ(refusal(written("huge.dae", huge)), "<float_array> 'pa' says 4294967295 values, its text holds at most 14");
    std::string primitives = test::collada_quad("1", "Y_UP");
    primitives.replace(primitives.find(R"(<polylist material="m" count="1")"), 32, R"(<polylist material="m" count="99999999")");
    EXPECT_EQ(refusal(written("primitives.dae", primitives)), "<polylist> says 99999999 primitives, more than the file could hold");
    std::string offset = test::collada_quad("1", "Y_UP");
    offset.replace(offset.find(R"(offset="1")"), 10, R"(offset="4294967296")");
    EXPECT_EQ(refusal(written("offset.dae", offset)), "an <input> offset of 4294967296 (more than 255)");
    std::string count = test::fbx_quad({});
    count.replace(count.find("Vertices: *12"), 13, "Vertices: *4294967296");
    EXPECT_EQ(refusal(written("count.fbx", count)), "not a readable FBX file (an array says 4294967296 elements, more than the file could hold)");
    // A 256-deep file is still read: the limit is the nesting, not the format.
    std::string fine = test::collada_quad("1", "Y_UP");
    std::string wrap, unwrap;
    for (int i = 0; i < 240; ++i) wrap += "<node>", unwrap += "</node>";
    fine.insert(fine.find("<node id="), wrap);
    fine.insert(fine.find("</visual_scene>"), unwrap);
    EXPECT_EQ(load_mesh(written("fine.dae", fine)).vertex_count(), 4u);
}

// A skin's <vertex_weights> index three arrays Assimp 5.2 never checks (both cases crashed it).
TEST(AssimpLoad, ColladaSkinIndicesAreCheckedFirst) {
    RS_REQUIRE_SHARED_ASSET(dae, "exchange/CesiumMan.dae");
    const std::string good = test::read_file(dae);
    std::string joint = good;
    const size_t v = joint.find("<v>") + 3;
    joint.replace(v, joint.find(' ', v) - v, "90000000");
    EXPECT_EQ(refusal(written("joint.dae", joint)), "a skin's <v> uses joint 90000000 of 19");
    std::string lists = good;
    lists.replace(lists.find(R"(<vertex_weights count="3273">)"), 29, R"(<vertex_weights count="10">)");
    EXPECT_EQ(refusal(written("lists.dae", lists)), "a skin's <vertex_weights> has 10 lists for 3273 positions");
}

// ---- the shared characters in FBX and Collada against their .glb ----------------------------

namespace {

// Per point of `a`, the distance to the nearest point of `b` (searched within `radius` in x, over
// b sorted by x); infinity when none is that close. The largest such distance.
float farthest_from(const std::vector<glm::vec3>& a, std::vector<glm::vec3> b, float radius) {
    std::sort(b.begin(), b.end(), [](const glm::vec3& p, const glm::vec3& q) { return p.x < q.x; });
    float worst = 0.0f;
    for (const glm::vec3& p : a) {
        float best = std::numeric_limits<float>::infinity();
        auto it = std::lower_bound(b.begin(), b.end(), p.x - radius, [](const glm::vec3& q, float x) { return q.x < x; });
        for (; it != b.end() && it->x <= p.x + radius; ++it) best = std::min(best, glm::distance(p, *it));
        worst = std::max(worst, best);
    }
    return worst;
}

const char* kExchange[] = {"CesiumMan", "Fox", "Quaternius_Wolf", "Quaternius_ModularMen_Casual"};

}  // namespace

TEST(AssimpExchange, EveryVertexSitsOnTheGlbsSurface) {
    RS_REQUIRE_SHARED_ASSET(probe, "exchange/CesiumMan.fbx");
    for (const char* name : kExchange) {
        const Mesh glb = load_mesh(test::shared_asset(std::string(name) + ".glb"));
        const float height = compute_bounds(glb).size().y;
        for (const char* ext : {".fbx", ".dae"}) {
            SCOPED_TRACE(std::string(name) + ext);
            const Mesh mesh = load_mesh(test::shared_asset(std::string("exchange/") + name + ext));
            EXPECT_EQ(mesh.triangle_count(), glb.triangle_count());
            EXPECT_EQ(mesh.vertex_count(), 3 * glb.triangle_count());  // one vertex per corner, nothing joined
            EXPECT_EQ(mesh.normals.size(), mesh.vertex_count());
            const float off = farthest_from(mesh.positions, glb.positions, 1e-3f * height) / height;
            const float missed = farthest_from(glb.positions, mesh.positions, 1e-3f * height) / height;  // nothing left out
            EXPECT_LE(off, 1e-4f);
            EXPECT_LE(missed, 1e-4f);
            std::printf("%s%s: farthest vertex %.2g of the height from the .glb's, farthest .glb vertex %.2g\n", name, ext, off, missed);
            EXPECT_EQ(mesh.materials.size(), glb.materials.size());
        }
    }
}

TEST(AssimpExchange, FittedWidgetsAndTheBuiltRigMatchTheGlbs) {
    RS_REQUIRE_SHARED_ASSET(probe, "exchange/CesiumMan.fbx");
    for (const char* name : kExchange) {
        const Scene glb = open_scene(test::shared_asset(std::string(name) + ".glb"));
        const Rig glb_rig = build_scene_rig(glb).result.rig;
        const float tol = 1e-3f * glb.bounds.size().y;
        for (const char* ext : {".fbx", ".dae"}) {
            SCOPED_TRACE(std::string(name) + ext);
            const Scene scene = open_scene(test::shared_asset(std::string("exchange/") + name + ext));
            EXPECT_EQ(scene.project.template_name, glb.project.template_name);
            ASSERT_EQ(scene.project.widgets.widgets.size(), glb.project.widgets.widgets.size());
            float widget_worst = 0.0f;
            for (size_t w = 0; w < glb.project.widgets.widgets.size(); ++w)
                widget_worst = std::max(widget_worst, glm::distance(scene.project.widgets.widgets[w].position, glb.project.widgets.widgets[w].position));
            EXPECT_LE(widget_worst, tol);
            const Rig rig = build_scene_rig(scene).result.rig;
            ASSERT_EQ(rig.skeleton.joints.size(), glb_rig.skeleton.joints.size());
            float joint_worst = 0.0f;
            for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
                joint_worst = std::max(joint_worst, glm::distance(rig.skeleton.joints[j].position(), glb_rig.skeleton.joints[j].position()));
            EXPECT_LE(joint_worst, tol);
            std::printf("%s%s: widgets within %.2g of the height of the .glb's, joints within %.2g\n", name, ext,
                        widget_worst / glb.bounds.size().y, joint_worst / glb.bounds.size().y);
        }
    }
}

// The skin set aside, read back (core/io/assimp_skin.h) as read_gltf_skin reads the .glb's: the
// same bones, FBX's at the artist's joint positions (NAME.joints.json), and each vertex weighted
// as the .glb vertex at its place.
TEST(AssimpExchange, TheSkinSetAsideMatchesTheGlbs) {
    RS_REQUIRE_SHARED_ASSET(probe, "exchange/CesiumMan.fbx");
    for (const char* name : {"CesiumMan", "Fox"}) {
        const std::string stem = name;
        const Mesh glb_mesh = load_mesh(test::shared_asset(stem + ".glb"));
        const GltfSkin glb = read_gltf_skin(test::shared_asset(stem + ".glb"));
        const float height = compute_bounds(glb_mesh).size().y;
        const json joints = parse_json(test::read_file(test::shared_asset(stem + ".joints.json")), stem);
        for (const char* ext : {".fbx", ".dae"}) {
            SCOPED_TRACE(stem + ext);
            const std::string file = test::shared_asset("exchange/" + stem + ext);
            const Mesh mesh = load_mesh(file);
            const GltfSkin skin = read_assimp_skin(file);
            ASSERT_EQ(skin.weights.vertex_count(), mesh.vertex_count());
            // Bones by name (Collada's may carry the armature's name in front).
            std::vector<int> glb_joint(skin.names.size(), -1);
            float joint_worst = 0.0f;
            size_t matched = 0;
            for (size_t j = 0; j < skin.names.size(); ++j) {
                for (size_t g = 0; g < glb.names.size(); ++g)
                    if (skin.names[j] == glb.names[g] || skin.names[j].ends_with("_" + glb.names[g])) glb_joint[j] = int(g);
                for (const json& a : joints["joints"])
                    if (glb_joint[j] >= 0 && a["name"] == glb.names[glb_joint[j]]) {
                        const glm::vec3 want(a["position"][0].get<float>(), a["position"][1].get<float>(), a["position"][2].get<float>());
                        joint_worst = std::max(joint_worst, glm::distance(glm::vec3(glm::inverse(skin.inverse_bind[j])[3]), want));
                        ++matched;
                    }
            }
            EXPECT_EQ(std::count(glb_joint.begin(), glb_joint.end(), -1), 0);
            EXPECT_GE(matched, glb.names.size() - 2);  // Collada may leave out unweighted bones
            // Collada's inverse binds are taken as the file states them; Blender writes CesiumMan's
            // relative to its rotated armature (1.1 of the height off; Fox's armature is not
            // rotated: 8e-7), so only FBX's are held to the artist's joints.
            if (std::string(ext) == ".fbx") {
                EXPECT_LE(joint_worst, 1e-4f * height);
            }
            // Weights: per vertex, the L1 distance to the .glb vertex at the same place (0 to 2).
            std::vector<size_t> order(glb_mesh.vertex_count());
            std::iota(order.begin(), order.end(), size_t(0));
            std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return glb_mesh.positions[a].x < glb_mesh.positions[b].x; });
            float worst = 0.0f;
            for (size_t v = 0; v < mesh.vertex_count(); ++v) {
                const glm::vec3 p = mesh.positions[v];
                size_t best = order[0];
                for (size_t k = 0; k < order.size(); ++k)  // nearest: the first within 1e-4 of the height
                    if (glm::distance(glb_mesh.positions[order[k]], p) <= 1e-4f * height) { best = order[k]; break; }
                std::map<int, float> diff;
                for (int k = 0; k < skin.weights.slots; ++k)
                    if (skin.weights.weights[v * skin.weights.slots + k] > 0.0f)
                        diff[glb_joint[skin.weights.bones[v * skin.weights.slots + k]]] += skin.weights.weights[v * skin.weights.slots + k];
                for (int k = 0; k < glb.weights.slots; ++k)
                    diff[glb.weights.bones[best * glb.weights.slots + k]] -= glb.weights.weights[best * glb.weights.slots + k];
                float l1 = 0.0f;
                for (const auto& [joint, d] : diff) l1 += std::fabs(d);
                worst = std::max(worst, l1);
            }
            EXPECT_LE(worst, 1e-3f);
            std::printf("%s%s: %zu bones, joints within %.2g of the height, weights within %.2g (L1)\n", name, ext, skin.names.size(),
                        joint_worst / height, worst);
        }
    }
}
