// Loaders on real files (shared/assets) and on every kind of bad input.
#include "core/base/input_error.h"
#include "core/base/json_util.h"
#include "core/io/mesh_load.h"
#include "core/mesh/topology.h"
#include "support/test_support.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace rs;

namespace {

struct AssetFacts {
    const char* file;
    size_t welded_vertices, triangles;
};

// Counts from shared/assets/README.md.
const AssetFacts kAssets[] = {
    {"Fox.glb", 290, 576},
    {"Quaternius_Wolf.glb", 983, 1962},
    {"Quaternius_ShibaInu.glb", 977, 1950},
    {"CesiumMan.glb", 2338, 4672},
    {"RiggedFigure.glb", 130, 256},
    {"Quaternius_ModularMen_Casual.glb", 3199, 6206},
    {"spot.obj", 2930, 5856},
    {"makehuman_body.obj", 13380, 26756},
    {"Quaternius_Bull.glb", 1221, 2418},
    {"Quaternius_Husky.glb", 962, 1920},
    {"Quaternius_Donkey.glb", 1002, 2000},
    {"Quaternius_Stegosaurus.glb", 1141, 2282},
    {"Quaternius_Rat.glb", 1998, 4004},
    {"Quaternius_Trex.glb", 912, 1820},
    {"Quaternius_George.glb", 4124, 7864},
    {"Quaternius_platformer_game_Character.glb", 1525, 2908},
};

// The bounds the asset's joints.json records for the mesh in its bind pose.
Bounds recorded_bounds(const std::string& joints_json) {
    const json j = parse_json(test::read_file(joints_json), joints_json);
    const auto& b = j["mesh_bbox_in_position_frame"];
    return {glm::vec3(b["min"][0], b["min"][1], b["min"][2]), glm::vec3(b["max"][0], b["max"][1], b["max"][2])};
}

std::string expect_load_error(const std::string& path) {
    try {
        load_mesh(path);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for " << path;
    return "";
}

}  // namespace

TEST(MeshLoad, SharedAssetsHaveTheirCounts) {
    RS_REQUIRE_SHARED_ASSET(probe, "Fox.glb");
    EXPECT_EQ(std::size(kAssets), test::shared_characters().size());  // every shared character is listed
    for (const AssetFacts& a : kAssets) {
        SCOPED_TRACE(a.file);
        const Mesh mesh = load_mesh(test::shared_asset(a.file));
        EXPECT_EQ(mesh.triangle_count(), a.triangles);
        EXPECT_EQ(build_topology(mesh).welded_positions, a.welded_vertices);
        EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
    }
}

TEST(MeshLoad, SkinnedGltfIsInItsBindPoseWithNodeTransforms) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    size_t checked = 0;
    for (const test::SharedCharacter& c : test::shared_characters()) {
        const std::string name = c.name.substr(0, c.name.rfind('.'));
        if (!std::filesystem::exists(test::shared_asset(name + ".artist.json")) || c.name.ends_with(".obj")) continue;
        SCOPED_TRACE(name);
        ++checked;
        const Mesh mesh = load_mesh(test::shared_asset(name + ".glb"));
        const Bounds want = recorded_bounds(test::shared_asset(name + ".joints.json"));
        const Bounds got = compute_bounds(mesh);
        const float tol = 1e-4f * glm::length(want.size());
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(got.min[k], want.min[k], tol);
            EXPECT_NEAR(got.max[k], want.max[k], tol);
        }
        // Vertex order is the file's own: the artist weight file's positions, taken in our vertex
        // order, give the same triangles. Some artist files are not in the mesh's frame (five sit
        // shifted by about 2% of the height, George is in another pose), so the check compares
        // each triangle's edge lengths, which a shift or a pose keeps and any reordering breaks.
        const json artist = parse_json(test::read_file(test::shared_asset(name + ".artist.json")), name);
        ASSERT_EQ(mesh.vertex_count(), artist["positions"].size());
        // Per edge of our triangles: its length from the artist's positions over ours, minus one,
        // sorted; `order` maps our vertex to the artist's.
        auto edge_changes = [&](const std::function<size_t(size_t)>& order) {
            auto theirs = [&](size_t v) {
                const json& p = artist["positions"][order(v)];
                return glm::vec3(p[0].get<float>(), p[1].get<float>(), p[2].get<float>());
            };
            std::vector<float> change;
            for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
                for (int e = 0; e < 3; ++e) {
                    const uint32_t a = mesh.indices[t + e], b = mesh.indices[t + (e + 1) % 3];
                    const float ours = glm::distance(mesh.positions[a], mesh.positions[b]);
                    if (ours > 1e-6f * glm::length(want.size())) change.push_back(std::fabs(glm::distance(theirs(a), theirs(b)) / ours - 1.0f));
                }
            std::sort(change.begin(), change.end());
            return change;
        };
        const std::vector<float> change = edge_changes([](size_t v) { return v; });
        ASSERT_GT(change.size(), mesh.triangle_count());
        EXPECT_LT(change[change.size() / 2], 1e-3f);        // the median edge keeps its length
        EXPECT_LT(change[change.size() * 95 / 100], 0.05f);  // and nearly all do
        // The check can fail: the same positions in reverse order break most edges.
        const size_t n = mesh.vertex_count();
        const std::vector<float> reversed = edge_changes([n](size_t v) { return n - 1 - v; });
        EXPECT_GT(reversed[reversed.size() / 2], 0.1f);
    }
    EXPECT_EQ(checked, 14u);  // the 14 skinned characters of ../shared/assets/README.md
}

TEST(MeshLoad, GltfMaterialsAndTexturesAreKept) {
    RS_REQUIRE_SHARED_ASSET(path, "CesiumMan.glb");
    const Mesh mesh = load_mesh(path);
    ASSERT_EQ(mesh.materials.size(), 1u);
    EXPECT_EQ(mesh.materials[0].base_color_texture, 0);
    ASSERT_EQ(mesh.textures.size(), 1u);
    EXPECT_GT(mesh.textures[0].encoded.size(), 1000u);
    EXPECT_EQ(mesh.uvs.size(), mesh.vertex_count());
    ASSERT_FALSE(mesh.primitives.empty());
    EXPECT_EQ(mesh.primitives[0].material, 0);
}

TEST(MeshLoad, ObjWithQuadsIsTriangulatedInFileOrder) {
    RS_REQUIRE_SHARED_ASSET(path, "makehuman_body.obj");
    const Mesh mesh = load_mesh(path);
    EXPECT_EQ(mesh.vertex_count(), 13380u);
    // The first "v" line of the file is vertex 0.
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line) && line.rfind("v ", 0) != 0) {}
    float x, y, z;
    ASSERT_EQ(std::sscanf(line.c_str(), "v %f %f %f", &x, &y, &z), 3);
    EXPECT_FLOAT_EQ(mesh.positions[0].x, x);
    EXPECT_FLOAT_EQ(mesh.positions[0].y, y);
    EXPECT_FLOAT_EQ(mesh.positions[0].z, z);
}

TEST(MeshLoad, FrontAxisRotatesIntoFacingPlusZ) {
    RS_REQUIRE_SHARED_ASSET(path, "spot.obj");
    const Bounds as_is = compute_bounds(load_mesh(path));
    const Bounds turned = compute_bounds(load_mesh(path, Axes{"-Z", "+Y"}));
    // Facing -Z turned to face +Z is a half turn about Y: z bounds swap and negate.
    EXPECT_NEAR(turned.max.z, -as_is.min.z, 1e-5f);
    EXPECT_NEAR(turned.min.z, -as_is.max.z, 1e-5f);
    EXPECT_NEAR(turned.max.y, as_is.max.y, 1e-5f);
}

TEST(MeshLoad, ZUpFileStandsUp) {
    const std::string dir = test::temp_dir();
    // A tall thin triangle pair along +Z, as a Z-up tool writes it, facing -Y.
    test::write_file(dir + "/zup.obj", "v 0 0 0\nv 0.1 0 0\nv 0 0 2\nv 0.1 0 2\nf 1 2 4\nf 1 4 3\n");
    const Bounds b = compute_bounds(load_mesh(dir + "/zup.obj", Axes{"-Y", "+Z"}));
    EXPECT_NEAR(b.size().y, 2.0f, 1e-6f);
    EXPECT_NEAR(b.size().z, 0.0f, 1e-6f);
}

TEST(MeshLoad, BadInputGivesOneLineErrorsNamingTheFile) {
    const std::string dir = test::temp_dir();
    const std::string missing = dir + "/missing.glb";
    EXPECT_NE(expect_load_error(missing).find("missing.glb: no such file"), std::string::npos);

    test::write_file(dir + "/char.c4d", "binary");
    EXPECT_NE(expect_load_error(dir + "/char.c4d").find("unknown file type '.c4d'"), std::string::npos);

    test::write_file(dir + "/corrupt.glb", "glTF garbage that is not a binary glTF");
    EXPECT_NE(expect_load_error(dir + "/corrupt.glb").find("corrupt.glb: not a readable glTF"), std::string::npos);

    test::write_file(dir + "/empty.obj", "# nothing\n");
    EXPECT_NE(expect_load_error(dir + "/empty.obj").find("empty.obj: the file has no"), std::string::npos);

    test::write_file(dir + "/points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    EXPECT_NE(expect_load_error(dir + "/points.obj").find("no triangles"), std::string::npos);

    test::write_file(dir + "/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_NE(expect_load_error(dir + "/nan.obj").find("NaN or infinite"), std::string::npos);

    test::write_file(dir + "/bad.ply", "not a ply\n");
    EXPECT_NE(expect_load_error(dir + "/bad.ply").find("bad.ply: not a PLY file"), std::string::npos);

    for (const std::string& msg : {expect_load_error(missing), expect_load_error(dir + "/corrupt.glb")})
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(MeshLoad, TruncatedGlbIsReportedNotCrashed) {
    RS_REQUIRE_SHARED_ASSET(path, "Fox.glb");
    const std::string bytes = test::read_file(path);
    const std::string dir = test::temp_dir();
    for (size_t keep : {size_t(20), bytes.size() / 2, bytes.size() - 100}) {
        test::write_file(dir + "/cut.glb", bytes.substr(0, keep));
        EXPECT_NE(expect_load_error(dir + "/cut.glb").find("cut.glb:"), std::string::npos) << keep;
    }
}

TEST(MeshLoad, GltfIndicesOutOfRangeAreReported) {
    // A minimal glTF with one triangle whose third index (7) is past its 3 vertices.
    const std::string dir = test::temp_dir();
    std::string bin;
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t idx[4] = {0, 1, 7, 0};
    bin.append(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    test::write_file(dir + "/tri.bin", bin);
    test::write_file(dir + "/tri.gltf", R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "buffers":[{"uri":"tri.bin","byteLength":44}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
    EXPECT_NE(expect_load_error(dir + "/tri.gltf").find("vertex index 7"), std::string::npos);
}
