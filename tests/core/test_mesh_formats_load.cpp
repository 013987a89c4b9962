// RigStudio's own OBJ, PLY, OFF and STL readers: what they read (counts, positions, UVs,
// normals, fans) and how they refuse (one line, the file, the line number, the field).
#include "core/base/input_error.h"
#include "core/io/mesh_load.h"
#include "core/io/obj_load.h"
#include "core/io/off_load.h"
#include "core/io/ply_load.h"
#include "core/io/stl_load.h"
#include "support/test_support.h"

#include <cstring>

using namespace rs;

namespace {

template <class Read>
std::string refusal(Read read, const std::string& bytes, const std::string& path) {
    try {
        read(bytes, path);
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error for " << path;
    return "";
}

// A unit quad (two triangles) in binary PLY of either byte order.
std::string binary_ply_quad(bool big_endian) {
    std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const auto put = [&](const void* p, size_t n) {
        std::string b(static_cast<const char*>(p), n);
        if (big_endian) std::reverse(b.begin(), b.end());
        s += b;
    };
    const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (const auto& v : xyz)
        for (float c : v) put(&c, 4);
    s += char(4);
    for (int32_t i : {0, 1, 2, 3}) put(&i, 4);
    return s;
}

}  // namespace

TEST(MeshFormats, ObjNegativeIndicesUvsAndNormals) {
    const Mesh m = read_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0.25 0.5\nvt 1 1\nvn 0 0 1\n"
                            "f -4/1/1 -3/2/1 -2/2/1 -1/2/1\n# a comment\ng group\nusemtl x\n",
                            "quad.obj");
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_EQ(m.uvs.size(), 4u);
    EXPECT_FLOAT_EQ(m.uvs[0].x, 0.25f);
    EXPECT_FLOAT_EQ(m.uvs[0].y, 0.5f);
    EXPECT_FLOAT_EQ(m.uvs[3].x, 1.0f);
    ASSERT_EQ(m.normals.size(), 4u);
    EXPECT_FLOAT_EQ(m.normals[2].z, 1.0f);
}

TEST(MeshFormats, ObjRefusalsNameTheLine) {
    const auto read = [](const std::string& b, const std::string& p) { return read_obj(b, p); };
    EXPECT_NE(refusal(read, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "a.obj").find("a.obj: line 4: vertex index '4' is out of range"),
              std::string::npos);
    EXPECT_NE(refusal(read, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "a.obj").find("line 4: vertex index 0 is not valid"), std::string::npos);
    EXPECT_NE(refusal(read, "v 0 0 0\nv 1e300 0 0\n", "a.obj").find("line 2: vertex coordinate '1e300' is NaN or infinite, or too large for a float"),
              std::string::npos);
    EXPECT_NE(refusal(read, "v 0 0\n", "a.obj").find("line 1: vertex coordinate is missing"), std::string::npos);
    EXPECT_NE(refusal(read, "v 0 0 0\nv 1 0 0\nf 1 2\n", "a.obj").find("line 3: a face needs at least 3 vertices"), std::string::npos);
    EXPECT_NE(refusal(read, "v 0 0 0\nf 1/x 1 1\n", "a.obj").find("line 2: texture coordinate index 'x' is not an integer"),
              std::string::npos);
}

TEST(MeshFormats, PlyAsciiAndBinaryBothByteOrders) {
    const Mesh ascii = read_ply("ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\nproperty float y\n"
                                "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
                                "element face 1\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int a\n"
                                "property int b\nend_header\n0 0 0 0 0 1 255\n1 0 0 0 0 1 0\n1 1 0 0 0 1 0\n0 1 0 0 0 1 9\n4 0 1 2 3\n0 1\n",
                                "quad.ply");
    EXPECT_EQ(ascii.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_EQ(ascii.normals.size(), 4u);
    EXPECT_FLOAT_EQ(ascii.normals[3].z, 1.0f);
    for (bool be : {false, true}) {
        const Mesh m = read_ply(binary_ply_quad(be), "quad.ply");
        ASSERT_EQ(m.positions.size(), 4u) << be;
        EXPECT_FLOAT_EQ(m.positions[2].x, 1.0f);
        EXPECT_FLOAT_EQ(m.positions[2].y, 1.0f);
        EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    }
}

TEST(MeshFormats, PlyCountsAreCheckedAgainstTheFileSize) {
    const auto read = [](const std::string& b, const std::string& p) { return read_ply(b, p); };
    std::string big = binary_ply_quad(false);
    big.replace(big.find("vertex 4"), 8, "vertex 100");
    EXPECT_NE(refusal(read, big, "big.ply").find("the header says 100 'vertex' rows, more than the 65 bytes"), std::string::npos);
    std::string huge_list = binary_ply_quad(false);
    huge_list.replace(huge_list.find("list uchar"), 10, "list int  ");  // the count is now 4 bytes of the indices
    EXPECT_NE(refusal(read, huge_list, "list.ply").find("list.ply: face 0: list 'vertex_indices' of"), std::string::npos);
    EXPECT_NE(refusal(read, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                      "idx.ply")
                  .find("idx.ply: line 13: vertex index 3 is out of range (the file has 3 vertices)"),
              std::string::npos);
    EXPECT_NE(refusal(read, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "xyz.ply")
                  .find("no x, y and z"),
              std::string::npos);
    EXPECT_NE(refusal(read, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "cut.ply").find("no end_header"),
              std::string::npos);
    EXPECT_NE(refusal(read, "ply\nformat ascii 1.0\nelgment vertex 1\nend_header\n", "typo.ply").find("typo.ply: line 3: unknown header line"),
              std::string::npos);
}

TEST(MeshFormats, OffReadsPolygonsAndRefusesBadCounts) {
    const Mesh m = read_off("# comment\nOFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0 # a corner\n0 1 0\n\n4 0 1 2 3 255 0 0\n", "quad.off");
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_FLOAT_EQ(m.positions[2].y, 1.0f);
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    const auto read = [](const std::string& b, const std::string& p) { return read_off(b, p); };
    EXPECT_NE(refusal(read, "OFF\n999999999 1 0\n0 0 0\n", "n.off").find("n.off: line 2: vertex count '999999999' is out of range"),
              std::string::npos);
    EXPECT_NE(refusal(read, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "i.off").find("i.off: line 6: vertex index '5' is out of range"),
              std::string::npos);
    EXPECT_NE(refusal(read, "OFF\n3 1 0\n0 0 0\n1 0 0\n", "t.off").find("t.off: the file ends after 2 of 3 vertices"), std::string::npos);
    EXPECT_NE(refusal(read, "not off\n", "x.off").find("x.off: not an OFF file"), std::string::npos);
}

TEST(MeshFormats, StlBinaryAndAsciiWeldSharedCorners) {
    // Two triangles sharing an edge: 6 corners, 4 distinct positions.
    const float tris[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
    std::string bin(80, ' ');
    const uint32_t n = 2;
    bin.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
        bin.append(12, '\0');
        bin.append(reinterpret_cast<const char*>(t), sizeof t);
        bin.append(2, '\0');
    }
    std::string ascii = "solid quad\n";
    for (const auto& t : tris) {
        ascii += " facet normal 0 0 1\n  outer loop\n";
        for (const auto& v : t) ascii += "   vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
        ascii += "  endloop\n endfacet\n";
    }
    ascii += "endsolid quad\n";
    for (const std::string& bytes : {bin, ascii}) {
        const Mesh m = read_stl(bytes, "quad.stl");
        ASSERT_EQ(m.positions.size(), 4u);
        EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    }
    const auto read = [](const std::string& b, const std::string& p) { return read_stl(b, p); };
    EXPECT_NE(refusal(read, bin.substr(0, bin.size() - 1), "cut.stl").find("cut.stl: binary STL says 2 triangles, which need 184 bytes, but the file has 183"),
              std::string::npos);
    EXPECT_NE(refusal(read, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n", "nan.stl").find("nan.stl: line 5: vertex coordinate 'nan'"),
              std::string::npos);
}

TEST(MeshFormats, SharedFuzzCasesAreRefusedWithTheirLine) {
    // ../shared/fuzz: files that crashed or hung OpenMesh's readers (the issue #16 campaign).
    const std::string probe = test::shared_asset("Fox.glb");
    if (probe.empty()) GTEST_SKIP() << "../shared is absent (fresh clone): skipped";
    const std::string dir = probe.substr(0, probe.rfind("/assets/")) + "/fuzz/";
    const std::pair<const char*, const char*> cases[] = {
        {"crash_3_build.obj", ": line 6821: vertex index"},  {"crash_6_widgets.obj", ": line 6402: vertex index"},
        {"crash_7_build.obj", ": line 8234: vertex index"},  {"crash_5_widgets.ply", ": line 3: unknown header line"},
        {"hang_1_widgets.ply", ": line 4: unknown header line"}, {"hang_2_build.ply", ": line 2: unknown PLY version"},
        {"hang_4_widgets.ply", ": line 8: unexpected text after the property's name"},
    };
    for (const auto& [file, want] : cases) {
        try {
            load_mesh(dir + file);
            ADD_FAILURE() << file << " was read";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(dir + file + want, 0), 0u) << e.what();
        }
    }
}
