#include "fuzz/seed_corpus.h"

#include "core/base/base64.h"
#include "core/base/json_util.h"
#include "core/pose/named_pose.h"
#include "core/project/project.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/widgets/widgets_file.h"
#include "support/exchange_samples.h"
#include "support/fbx_binary.h"
#include "support/test_support.h"

#include <cstring>

namespace rs::fuzz {

namespace {

// A unit cube: 8 corners, 6 quads (outward, counter-clockwise).
const float kCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

std::string num(float v) { return std::to_string(v); }

std::string cube_obj() {
    std::string s = "# cube\nmtllib cube.mtl\no cube\n";
    for (const auto& c : kCorners) s += "v " + num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + "\n";
    s += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 -1\nvn 0 0 1\n";
    for (const auto& q : kQuads) {
        s += "f";
        for (int k = 0; k < 4; ++k) s += " " + std::to_string(q[k] + 1) + "/" + std::to_string(k + 1) + "/" + std::to_string(k % 2 + 1);
        s += "\n";
    }
    return s + "f -1 -2 -3\n";
}

std::string ply_header(const char* format) {
    return std::string("ply\nformat ") + format + " 1.0\ncomment seed\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
           "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string cube_ply_ascii() {
    std::string s = ply_header("ascii");
    for (const auto& c : kCorners) s += num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + " 0 0 1 200\n";
    for (const auto& q : kQuads) s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
    return s;
}

template <class T>
void put(std::string& s, T v, bool big_endian) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);
    if (big_endian) std::reverse(b, b + sizeof v);
    s.append(b, sizeof v);
}

std::string cube_ply_binary(bool big_endian) {
    std::string s = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian");
    for (const auto& c : kCorners) {
        for (float v : {c[0], c[1], c[2], 0.0f, 0.0f, 1.0f}) put(s, v, big_endian);
        s += char(200);
    }
    for (const auto& q : kQuads) {
        s += char(4);
        for (int k = 0; k < 4; ++k) put(s, int32_t(q[k]), big_endian);
    }
    return s;
}

std::string cube_off() {
    std::string s = "OFF\n# cube\n8 6 12\n";
    for (const auto& c : kCorners) s += num(c[0]) + " " + num(c[1]) + " " + num(c[2]) + "\n";
    for (const auto& q : kQuads) s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + " 255 0 0\n";
    return s;
}

std::string cube_stl(bool binary) {
    std::string s = binary ? std::string(80, 'h') : "solid cube\n";
    if (binary) put(s, uint32_t(12), false);
    for (const auto& q : kQuads)
        for (int t = 0; t < 2; ++t) {
            const int tri[3] = {q[0], q[t + 1], q[t + 2]};
            if (binary) {
                for (int k = 0; k < 3; ++k) put(s, 0.0f, false);
                for (int v : tri)
                    for (int k = 0; k < 3; ++k) put(s, kCorners[v][k], false);
                put(s, uint16_t(0), false);
            } else {
                s += "facet normal 0 0 1\n outer loop\n";
                for (int v : tri) s += "  vertex " + num(kCorners[v][0]) + " " + num(kCorners[v][1]) + " " + num(kCorners[v][2]) + "\n";
                s += " endloop\nendfacet\n";
            }
        }
    return binary ? s : s + "endsolid cube\n";
}

// A skinned, animated, textured tetrahedron with a project in its extras: the glTF reader's
// every path (accessors of four kinds, a skin with inverse binds, a sampler, images).
struct GltfParts {
    std::string json, bin;
};

GltfParts tetra_gltf(const std::string& project_json) {
    std::string bin;
    const float pos[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& p : pos)
        for (float v : p) put(bin, v, false);                                   // 0..47 POSITION
    for (int i = 0; i < 4; ++i) put(bin, 0.0f, false), put(bin, 1.0f, false), put(bin, 0.0f, false);  // 48..95 NORMAL
    for (int i = 0; i < 4; ++i) put(bin, 0.5f, false), put(bin, 0.25f, false);  // 96..127 TEXCOORD_0
    for (int i = 0; i < 4; ++i) bin += std::string{char(0), char(1), char(0), char(0)};  // 128..143 JOINTS_0
    for (int i = 0; i < 4; ++i) put(bin, 0.75f, false), put(bin, 0.25f, false), put(bin, 0.0f, false), put(bin, 0.0f, false);  // 144..207
    for (uint16_t i : {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}) put(bin, i, false);  // 208..231 indices
    for (int m = 0; m < 2; ++m)
        for (int k = 0; k < 16; ++k) put(bin, k % 5 == 0 ? 1.0f : 0.0f, false);  // 232..359 inverse binds
    put(bin, 0.0f, false), put(bin, 1.0f, false);                               // 360..367 times
    for (int k = 0; k < 8; ++k) put(bin, k % 4 == 3 ? 1.0f : 0.0f, false);      // 368..399 rotations
    bin += "\x89PNG fake image";                                                  // 400..414 (kept encoded)
    while (bin.size() % 4) bin += '\0';
    const std::string j = R"({"asset":{"version":"2.0","extras":{"rigstudio":)" + project_json + R"(}},"scene":0,
 "scenes":[{"nodes":[0,1]}],
 "nodes":[{"name":"body","mesh":0,"skin":0},{"name":"root","children":[2],"translation":[0,0.5,0]},
          {"name":"tip","rotation":[0,0,0,1],"scale":[1,1,1]}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2,"JOINTS_0":3,"WEIGHTS_0":4},"indices":5,"material":0}]}],
 "materials":[{"name":"skin","pbrMetallicRoughness":{"baseColorFactor":[1,0.5,0.5,1],"baseColorTexture":{"index":0}}}],
 "textures":[{"source":0}],"images":[{"bufferView":9,"mimeType":"image/png"}],
 "skins":[{"joints":[1,2],"inverseBindMatrices":6,"skeleton":1}],
 "animations":[{"name":"bend","channels":[{"sampler":0,"target":{"node":2,"path":"rotation"}}],
                "samplers":[{"input":7,"output":8,"interpolation":"STEP"}]}],
 "buffers":[{"byteLength":)" + std::to_string(bin.size()) + R"(URI}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
   {"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":16},
   {"buffer":0,"byteOffset":144,"byteLength":64},{"buffer":0,"byteOffset":208,"byteLength":24},
   {"buffer":0,"byteOffset":232,"byteLength":128},{"buffer":0,"byteOffset":360,"byteLength":8},
   {"buffer":0,"byteOffset":368,"byteLength":32},{"buffer":0,"byteOffset":400,"byteLength":15}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},
   {"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},{"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
   {"bufferView":3,"componentType":5121,"count":4,"type":"VEC4"},{"bufferView":4,"componentType":5126,"count":4,"type":"VEC4"},
   {"bufferView":5,"componentType":5123,"count":12,"type":"SCALAR"},{"bufferView":6,"componentType":5126,"count":2,"type":"MAT4"},
   {"bufferView":7,"componentType":5126,"count":2,"type":"SCALAR","min":[0],"max":[1]},
   {"bufferView":8,"componentType":5126,"count":2,"type":"VEC4"}]})";
    return {j, bin};
}

std::string glb(const GltfParts& g) {
    std::string j = g.json;
    j.replace(j.find("URI"), 3, "");
    while (j.size() % 4) j += ' ';
    std::string s = "glTF";
    put(s, uint32_t(2), false);
    put(s, uint32_t(12 + 8 + j.size() + 8 + g.bin.size()), false);
    put(s, uint32_t(j.size()), false);
    s += "JSON" + j;
    put(s, uint32_t(g.bin.size()), false);
    s += std::string("BIN\0", 4) + g.bin;
    return s;
}

std::string gltf_with_data_uri(const GltfParts& g) {
    std::string j = g.json;
    j.replace(j.find("URI"), 3, R"(,"uri":"data:application/octet-stream;base64,)" + base64_encode(g.bin) + "\"");
    return j;
}

const char* kSkeleton = R"({"joints":[{"name":"root","head":[0,0,0],"tail":[0,0.5,0],"parent":-1,"deform":false},
 {"name":"spine","head":[0,0.5,0],"tail":[0,1,0],"parent":0},{"name":"arm","head":[0,1,0],"tail":[0.5,1,0],"parent":1,"deform":true}]})";
const char* kWeights = R"({"bones":["root","spine","arm"],"vertex_order":"original",
 "weights":[[[1,0.75],[2,0.25]],[[1,1.0]],null,[]],"positions":[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]})";

}  // namespace

const char* target_name(Target t) {
    switch (t) {
        case Target::Mesh: return "mesh";
        case Target::Project: return "project";
        case Target::Widgets: return "widgets";
        case Target::Pose: return "pose";
        case Target::Skeleton: return "skeleton";
        case Target::Weights: return "weights";
        case Target::Template: return "template";
    }
    return "?";
}

FuzzContext make_context() {
    const Scene scene = open_scene(bundled_sample("quadruped"));
    return {scene.project.widgets, build_scene_rig(scene).result.rig};
}

std::vector<Seed> make_seeds(const FuzzContext& context) {
    // A project with a pose and a library entry, from the bundled quadruped.
    const Scene scene = open_scene(bundled_sample("quadruped"));
    Project project = scene.project;
    RigPose pose = rest_pose(context.rig);
    for (size_t c = 0; c < pose.channels.size(); c += 7) pose.channels[c].rotate = glm::vec3(10.0f, -20.0f, 5.0f);
    for (size_t a = 0; a < pose.attributes.size(); a += 5)
        pose.attributes[a] = 0.5f * (context.rig.attributes[a].min + context.rig.attributes[a].max);
    project.pose = capture_pose(context.rig, pose);
    project.library.push_back({"seed pose", project.pose, std::string("\x89PNG\r\n\x1a\n tiny", 13)});
    const std::string project_json = project_to_json(project, "/tmp/seed.rig.json");
    const GltfParts tetra = tetra_gltf(json::parse(project_json).dump());

    std::vector<Seed> seeds = {
        {"cube.obj", Target::Mesh, cube_obj(), false},
        {"cube.ply", Target::Mesh, cube_ply_ascii(), false},
        {"cube_le.ply", Target::Mesh, cube_ply_binary(false), false},
        {"cube_be.ply", Target::Mesh, cube_ply_binary(true), false},
        {"cube.off", Target::Mesh, cube_off(), false},
        {"cube.stl", Target::Mesh, cube_stl(false), false},
        {"cube_bin.stl", Target::Mesh, cube_stl(true), false},
        {"tetra.glb", Target::Mesh, glb(tetra), false},
        {"tetra.gltf", Target::Mesh, gltf_with_data_uri(tetra), true},
        {"quad.fbx", Target::Mesh, test::fbx_quad({2.54, 2, 1, 1, -1, 0, 1}), false},
        {"quad_bin.fbx", Target::Mesh, test::fbx_quad_binary({}), false},
        {"quad.dae", Target::Mesh, test::collada_quad("0.01", "Z_UP"), false},
        {"seed.rig.json", Target::Project, project_json, true},
        {"seed.widgets.json", Target::Widgets, widgets_to_json(context.widgets, "quadruped"), true},
        {"seed.pose.json", Target::Pose, named_pose_json(project.pose).dump(2), true},
        {"seed.skel.json", Target::Skeleton, kSkeleton, true},
        {"seed.weights.json", Target::Weights, kWeights, true},
        {"leg.json", Target::Template, test::read_file(test::bundled_asset("templates/leg.json")), true},
        {"hand.json", Target::Template, test::read_file(test::bundled_asset("templates/hand.json")), true},
    };
    // Real characters, when ../shared is there (a fresh clone fuzzes the made seeds only).
    if (const std::string fox = test::shared_asset("Fox.glb"); !fox.empty()) {
        seeds.push_back({"Fox.glb", Target::Mesh, test::read_file(fox), false});
        seeds.push_back({"Fox.skel.json", Target::Skeleton, test::read_file(test::shared_asset("Fox.skel.json")), true});
    }
    // The same fox skinned and animated as Blender writes FBX and Collada: Assimp's skin paths.
    if (const std::string fbx = test::shared_asset("exchange/Fox.fbx"); !fbx.empty()) {
        seeds.push_back({"Fox.fbx", Target::Mesh, test::read_file(fbx), false});
        seeds.push_back({"Fox.dae", Target::Mesh, test::read_file(test::shared_asset("exchange/Fox.dae")), false});
    }
    return seeds;
}

}  // namespace rs::fuzz
