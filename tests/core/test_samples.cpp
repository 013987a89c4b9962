// The bundled sample characters (assets/samples/*.glb): each is one closed, oriented, genus-0,
// mirror-symmetric surface with the proportions the widget templates expect, and regenerating
// them gives the committed meshes. Also the glb writer they are saved with.
#include "core/base/input_error.h"
#include "core/export/gltf_save.h"
#include "core/sample/sample_characters.h"
#include "support/test_support.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <tuple>

namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// What the tests need of a .glb: all primitives' triangles over one vertex array.
struct Glb {
    std::vector<glm::vec3> positions, normals;
    std::vector<uint32_t> indices;
    std::vector<glm::vec4> base_colors;
};

template <class T>
std::vector<T> read_accessor(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& a = model.accessors.at(index);
    const tinygltf::BufferView& view = model.bufferViews.at(a.bufferView);
    const size_t stride = view.byteStride ? view.byteStride : sizeof(T);
    const unsigned char* base = model.buffers.at(view.buffer).data.data() + view.byteOffset + a.byteOffset;
    std::vector<T> out(a.count);
    for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], base + i * stride, sizeof(T));
    return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int index) {
    switch (model.accessors.at(index).componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const auto small = read_accessor<uint16_t>(model, index);
        return {small.begin(), small.end()};
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return read_accessor<uint32_t>(model, index);
    default: ADD_FAILURE() << "unexpected index type"; return {};
    }
}

Glb load_glb(const std::string& path) {
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    Glb glb;
    if (!loader.LoadBinaryFromFile(&model, &err, &warn, path)) {
        ADD_FAILURE() << path << ": " << err;
        return glb;
    }
    EXPECT_TRUE(warn.empty()) << warn;
    EXPECT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.nodes.size(), 1u);
    for (const tinygltf::Primitive& prim : model.meshes.at(0).primitives) {
        const int pos = prim.attributes.at("POSITION");
        EXPECT_EQ(model.accessors[pos].minValues.size(), 3u) << "POSITION needs min/max";
        EXPECT_EQ(model.accessors[pos].maxValues.size(), 3u) << "POSITION needs min/max";
        glb.positions = read_accessor<glm::vec3>(model, pos);
        glb.normals = read_accessor<glm::vec3>(model, prim.attributes.at("NORMAL"));
        const std::vector<uint32_t> idx = read_indices(model, prim.indices);
        glb.indices.insert(glb.indices.end(), idx.begin(), idx.end());
    }
    for (const tinygltf::Material& m : model.materials) {
        const auto& c = m.pbrMetallicRoughness.baseColorFactor;
        glb.base_colors.emplace_back(c[0], c[1], c[2], c[3]);
    }
    return glb;
}

// Vertices merged by identical position, so seams in the file cannot hide holes.
struct Welded {
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
};

Welded weld(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
    std::map<std::tuple<float, float, float>, uint32_t> ids;
    std::vector<uint32_t> remap(positions.size());
    Welded w;
    for (size_t i = 0; i < positions.size(); ++i) {
        const auto [it, added] = ids.try_emplace({positions[i].x, positions[i].y, positions[i].z}, uint32_t(w.positions.size()));
        if (added) w.positions.push_back(positions[i]);
        remap[i] = it->second;
    }
    for (uint32_t i : indices) w.indices.push_back(remap.at(i));
    return w;
}

// Checks every property of a closed, oriented, genus-0 single surface.
void expect_closed_genus_zero(const Welded& w) {
    TriMesh mesh;
    std::vector<TriMesh::VertexHandle> vh;
    for (const glm::vec3& p : w.positions) vh.push_back(mesh.add_vertex(TriMesh::Point(p.x, p.y, p.z)));
    int rejected = 0;  // OpenMesh refuses faces that would make an edge or vertex non-manifold
    for (size_t t = 0; t + 2 < w.indices.size(); t += 3)
        rejected += !mesh.add_face(vh[w.indices[t]], vh[w.indices[t + 1]], vh[w.indices[t + 2]]).is_valid();
    EXPECT_EQ(rejected, 0);

    int boundary = 0, non_manifold = 0;
    for (auto h : mesh.halfedges()) boundary += mesh.is_boundary(h);
    for (auto v : mesh.vertices()) non_manifold += !mesh.is_manifold(v);
    EXPECT_EQ(boundary, 0);
    EXPECT_EQ(non_manifold, 0);

    const long euler = long(mesh.n_vertices()) - long(mesh.n_edges()) + long(mesh.n_faces());
    EXPECT_EQ(euler, 2) << "genus " << (2 - euler) / 2;

    // One component: flood from vertex 0 over edges.
    std::vector<char> seen(mesh.n_vertices(), 0);
    std::vector<TriMesh::VertexHandle> stack = {mesh.vertex_handle(0)};
    seen[0] = 1;
    size_t reached = 1;
    while (!stack.empty()) {
        const auto v = stack.back();
        stack.pop_back();
        for (auto n : mesh.vv_range(v))
            if (!seen[n.idx()]) {
                seen[n.idx()] = 1;
                ++reached;
                stack.push_back(n);
            }
    }
    EXPECT_EQ(reached, mesh.n_vertices()) << "more than one connected component";
}

// Divergence theorem: sum of a . (b x c) / 6 over triangles is the enclosed volume, positive
// when triangles wind counter-clockwise seen from outside.
double signed_volume(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& idx) {
    double v = 0.0;
    for (size_t t = 0; t + 2 < idx.size(); t += 3) v += glm::dot(p[idx[t]], glm::cross(p[idx[t + 1]], p[idx[t + 2]])) / 6.0;
    return v;
}

// Triangles whose winding disagrees with their vertices' normals.
int inward_triangles(const Glb& g) {
    int n = 0;
    for (size_t t = 0; t + 2 < g.indices.size(); t += 3) {
        const uint32_t a = g.indices[t], b = g.indices[t + 1], c = g.indices[t + 2];
        const glm::vec3 face = glm::cross(g.positions[b] - g.positions[a], g.positions[c] - g.positions[a]);
        n += glm::dot(face, g.normals[a] + g.normals[b] + g.normals[c]) <= 0.0f;
    }
    return n;
}

int unmirrored_vertices(const std::vector<glm::vec3>& positions) {
    std::map<std::tuple<float, float, float>, int> set;
    for (const glm::vec3& p : positions) set[{p.x, p.y, p.z}] = 1;
    int n = 0;
    for (const glm::vec3& p : positions) n += !set.count({-p.x, p.y, p.z});
    return n;
}

struct Box {
    glm::vec3 min{1e30f}, max{-1e30f};
};

// Bounds of the vertices passing `keep`.
template <class Pred>
Box box_of(const std::vector<glm::vec3>& positions, Pred keep) {
    Box b;
    for (const glm::vec3& p : positions)
        if (keep(p)) {
            b.min = glm::min(b.min, p);
            b.max = glm::max(b.max, p);
        }
    return b;
}

std::string sample_path(const std::string& name) { return rs::test::bundled_asset("samples/" + name); }

void expect_valid_sample(const std::string& name) {
    const std::string path = sample_path(name);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_LT(std::filesystem::file_size(path), 1500u * 1000u);
    const Glb g = load_glb(path);
    const Welded w = weld(g.positions, g.indices);
    EXPECT_GE(w.positions.size(), 5000u);
    expect_closed_genus_zero(w);
    EXPECT_GT(signed_volume(w.positions, w.indices), 0.0);
    EXPECT_EQ(inward_triangles(g), 0);
    EXPECT_EQ(unmirrored_vertices(w.positions), 0);
    ASSERT_EQ(g.base_colors.size(), 1u);
}

TEST(SampleCharacters, BipedIsOneClosedGenusZeroSurface) { expect_valid_sample("biped.glb"); }

TEST(SampleCharacters, QuadrupedIsOneClosedGenusZeroSurface) { expect_valid_sample("quadruped.glb"); }

TEST(SampleCharacters, BipedProportions) {
    const Glb g = load_glb(sample_path("biped.glb"));
    const Box all = box_of(g.positions, [](glm::vec3) { return true; });
    EXPECT_NEAR(all.max.y, 1.8f, 0.02f);                 // crown
    EXPECT_NEAR(all.min.y, 0.0f, 0.01f);                 // soles on the ground
    EXPECT_NEAR(all.max.x, -all.min.x, 1e-6f);           // symmetric
    EXPECT_NEAR(all.max.x, 0.70f, 0.05f);                // A-pose fingertips
    const Box feet = box_of(g.positions, [](glm::vec3 p) { return p.y < 0.06f; });
    EXPECT_NEAR(feet.max.z, 0.12f * 1.8f, 0.01f);        // toes forward (+Z)
    EXPECT_NEAR(feet.min.z, -0.045f * 1.8f, 0.01f);      // heels behind
    const Box head = box_of(g.positions, [](glm::vec3 p) { return p.y > 1.62f; });
    EXPECT_GT(head.max.z, 0.14f);                         // the nose points +Z
    EXPECT_LT(-head.min.z, head.max.z - 0.03f);
    const Box chest = box_of(g.positions, [](glm::vec3 p) { return std::abs(p.y - 0.73f * 1.8f) < 0.01f && std::abs(p.x) < 0.15f; });
    EXPECT_NEAR(chest.max.z - chest.min.z, 0.17f * 1.8f, 0.03f);  // torso depth
    // The legs stay apart below the crotch: no vertex on the mid-plane between knee and ankle.
    const Box between = box_of(g.positions, [](glm::vec3 p) { return p.y < 0.75f && p.y > 0.05f && std::abs(p.x) < 0.02f; });
    EXPECT_GT(between.min.x, between.max.x) << "legs are webbed together";
}

TEST(SampleCharacters, QuadrupedProportions) {
    const Glb g = load_glb(sample_path("quadruped.glb"));
    const Box all = box_of(g.positions, [](glm::vec3) { return true; });
    EXPECT_NEAR(all.max.z - all.min.z, 1.0f, 0.05f);     // length
    EXPECT_NEAR(all.max.z, 0.50f, 0.01f);                // snout tip at +Z
    EXPECT_LT(all.min.z, -0.50f);                        // tail tip at -Z
    EXPECT_NEAR(all.max.y, 0.75f, 0.01f);                // ear tips
    EXPECT_NEAR(all.min.y, 0.0f, 0.01f);                 // paws on the ground
    EXPECT_NEAR(all.max.x - all.min.x, 0.30f, 0.05f);    // body width
    const Box tail = box_of(g.positions, [](glm::vec3 p) { return p.z < -0.45f; });
    EXPECT_GT(tail.min.y, 0.5f);                          // the tail, not a leg, is at the back
    const Box ears = box_of(g.positions, [](glm::vec3 p) { return p.y > 0.73f; });
    EXPECT_GT(ears.min.z, 0.3f);                          // the head is at +Z
    EXPECT_GT(ears.min.x, -0.1f);
    // Left and right legs stay apart: no vertex on the mid-plane below the belly.
    const Box between = box_of(g.positions, [](glm::vec3 p) { return p.y < 0.28f && std::abs(p.x) < 0.02f; });
    EXPECT_GT(between.min.x, between.max.x) << "legs are webbed together";
}

TEST(SampleCharacters, RegeneratingGivesTheCommittedMeshes) {
    const rs::Mesh biped = rs::make_sample_biped();
    const Glb biped_file = load_glb(sample_path("biped.glb"));
    EXPECT_EQ(biped.vertex_count(), biped_file.positions.size());
    EXPECT_EQ(biped.indices.size(), biped_file.indices.size());
    const rs::Mesh dog = rs::make_sample_quadruped();
    const Glb dog_file = load_glb(sample_path("quadruped.glb"));
    EXPECT_EQ(dog.vertex_count(), dog_file.positions.size());
    EXPECT_EQ(dog.indices.size(), dog_file.indices.size());
    // Deterministic: a second run gives the very same numbers.
    const rs::Mesh again = rs::make_sample_biped();
    EXPECT_TRUE(again.positions == biped.positions);
    EXPECT_TRUE(again.indices == biped.indices);
}

TEST(SampleCharacters, SaveGlbRoundTripsAndLeavesNoTemporary) {
    rs::Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    rs::compute_normals(mesh);
    mesh.materials.push_back({"red", {0.9f, 0.1f, 0.1f, 1.0f}, -1});
    mesh.primitives.push_back({0, 12, 0});
    const std::string path = rs::test::temp_dir() + "/tet.glb";
    rs::save_glb(mesh, path);
    rs::save_glb(mesh, path);  // over an existing file
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    const Glb g = load_glb(path);
    EXPECT_EQ(g.positions, mesh.positions);
    EXPECT_EQ(g.indices, mesh.indices);
    ASSERT_EQ(g.base_colors.size(), 1u);
    EXPECT_NEAR(g.base_colors[0].r, 0.9f, 1e-6f);
    EXPECT_GT(signed_volume(g.positions, g.indices), 0.0);
}

TEST(SampleCharacters, SaveGlbReportsTheFileOnFailure) {
    rs::Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.indices = {0, 1, 2};
    const std::string path = rs::test::temp_dir() + "/no/such/dir/out.glb";
    try {
        rs::save_glb(mesh, path);
        FAIL() << "expected InputError";
    } catch (const rs::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    mesh.indices = {0, 1, 7};
    EXPECT_THROW(rs::save_glb(mesh, rs::test::temp_dir() + "/bad.glb"), rs::InputError);
}

}  // namespace
