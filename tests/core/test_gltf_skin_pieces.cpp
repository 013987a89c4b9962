// A character in pieces, as read_gltf_skin reads it: every skin over the first skin's joints is
// read (one mesh cut into parts, a skin each), a mesh hung unskinned under a joint follows that
// joint (a robot's rigid parts: glTF moves it with its node), and anything else is unweighted.
#include "core/base/base64.h"
#include "core/io/gltf_load.h"
#include "core/io/mesh_load.h"
#include "support/test_support.h"

#include <cstring>

using namespace rs;

namespace {

// Bytes of a float or byte array.
template <typename T>
std::string bytes_of(const std::vector<T>& v) {
    std::string out(v.size() * sizeof(T), '\0');
    std::memcpy(out.data(), v.data(), out.size());
    return out;
}

// Joints hip (node 0) and arm (1, under the hip, 1 up). Triangles, in the order the nodes are
// visited: one hung unskinned under the arm through a node without a mesh (5 under 4), one
// skinned by skin 0 to the hip (2), one by skin 1 (the same joints) to the arm (3), one by
// skin 2 (the arm alone: other joints, 7), and one unskinned under no joint (6, a root).
std::string pieces_gltf() {
    const std::string positions = bytes_of(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const std::string to_first = bytes_of(std::vector<uint8_t>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    const std::string to_second = bytes_of(std::vector<uint8_t>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
    const std::string weights = bytes_of(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
    const std::string buffer = positions + to_first + to_second + weights;  // 36, 12, 12, 48 bytes
    const std::string views = R"([{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12},
        {"buffer":0,"byteOffset":48,"byteLength":12},{"buffer":0,"byteOffset":60,"byteLength":48}])";
    const std::string accessors = R"([{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
        {"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"},{"bufferView":2,"componentType":5121,"count":3,"type":"VEC4"},
        {"bufferView":3,"componentType":5126,"count":3,"type":"VEC4"}])";
    const std::string meshes = R"([{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":3}}]},
        {"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":2,"WEIGHTS_0":3}}]},{"primitives":[{"attributes":{"POSITION":0}}]}])";
    const std::string nodes = R"([{"name":"hip","children":[1,2,3,7]},{"name":"arm","translation":[0,1,0],"children":[4]},
        {"name":"skinned to the hip","mesh":0,"skin":0},{"name":"skinned to the arm","mesh":1,"skin":1},
        {"name":"holder","children":[5]},{"name":"rigid","mesh":2},{"name":"loose","mesh":2},
        {"name":"other skin","mesh":0,"skin":2}])";
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,6]}],"nodes":)" + nodes + R"(,"meshes":)" + meshes +
           R"(,"skins":[{"joints":[0,1]},{"joints":[0,1]},{"joints":[1]}],"accessors":)" + accessors + R"(,"bufferViews":)" + views +
           R"(,"buffers":[{"byteLength":)" + std::to_string(buffer.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
           base64_encode(buffer) + "\"}]}";
}

}  // namespace

TEST(GltfSkinPieces, SkinsOverTheSameJointsAndRigidPartsAreRead) {
    const std::string path = test::temp_dir() + "/pieces.gltf";
    test::write_file(path, pieces_gltf());
    const Mesh mesh = load_mesh(path);
    const GltfSkin skin = read_gltf_skin(path);
    ASSERT_EQ(mesh.vertex_count(), 15u);  // five triangles, in the order the nodes are visited
    ASSERT_EQ(skin.weights.vertex_count(), 15u);
    ASSERT_EQ(skin.names, (std::vector<std::string>{"hip", "arm"}));
    // Per triangle: the joint in slot 0 and the weights' sum over the slots.
    const std::vector<int> joint = {1, 0, 1, 0, 0};
    const std::vector<float> sum = {1, 1, 1, 0, 0};
    const char* what[] = {"rigid under the arm", "skin 0", "skin 1 (same joints)", "skin 2 (other joints)", "under no joint"};
    for (size_t t = 0; t < 5; ++t)
        for (size_t v = 3 * t; v < 3 * t + 3; ++v) {
            SCOPED_TRACE(what[t]);
            float total = 0.0f;
            for (int k = 0; k < skin.weights.slots; ++k) total += skin.weights.weights[v * size_t(skin.weights.slots) + size_t(k)];
            EXPECT_EQ(skin.weights.bones[v * size_t(skin.weights.slots)], joint[t]);
            EXPECT_FLOAT_EQ(total, sum[t]);
        }
    // The rigid triangle sits where its node puts it: 1 up, with the arm.
    EXPECT_FLOAT_EQ(mesh.positions[0].y, 1.0f);
    EXPECT_FLOAT_EQ(mesh.positions[2].y, 2.0f);
}
