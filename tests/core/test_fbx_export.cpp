// The FBX writer's parts: the binary record encoding (walked back by offsets as any reader
// does), FBX's Euler angles, a multi-frame take's keys, and the whole export read back by Assimp (RigStudio's FBX importer,
// another implementation than the writer): the same vertices, joints, inverse binds, weights,
// and materials. Blender's importer is the e2e check (tests/e2e/test_cli_fbx.cpp).
#include "core/export/fbx_binary.h"
#include "core/export/fbx_objects.h"
#include "core/export/fbx_takes.h"
#include "core/io/assimp_skin.h"
#include "core/io/mesh_load.h"
#include "core/project/scene_export.h"
#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <set>

using namespace rs;

namespace {

template <class T>
T unaligned(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

uint32_t u32(const std::string& s, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, s.data() + at, 4);
    return v;
}

// Walks records from `at` up to a null record as a reader does; returns the names seen, depth
// first, and where the walk ended (just past the null record).
size_t walk(const std::string& s, size_t at, std::vector<std::string>& names) {
    while (true) {
        const uint32_t end = u32(s, at);
        if (end == 0) return at + 13;  // the null record
        const uint32_t props = u32(s, at + 8);
        const size_t name_length = uint8_t(s[at + 12]);
        names.push_back(s.substr(at + 13, name_length));
        const size_t children = at + 13 + name_length + props;
        if (children < end) {
            EXPECT_EQ(walk(s, children, names), end);
        }
        at = end;
    }
}

}  // namespace

TEST(FbxBinary, RecordsEndWhereTheirOffsetsSayAndTheFooterIsAligned) {
    FbxRecord a("Alpha");
    a.i32(7).f64(2.5).str("text");
    FbxRecord& nested = a.add(FbxRecord("Nested"));
    const std::vector<double> values{1.0, 2.0, 3.0};
    nested.f64s(values);
    a.add(FbxRecord("Bare"));
    const std::string s = encode_fbx({a, FbxRecord("Beta")});
    EXPECT_EQ(s.substr(0, 23), std::string("Kaydara FBX Binary  \0\x1a\0", 23));
    EXPECT_EQ(u32(s, 23), 7400u);
    // Alpha's properties: I (5 bytes), D (9), S (5 + 4).
    EXPECT_EQ(u32(s, 27 + 4), 3u);
    EXPECT_EQ(u32(s, 27 + 8), 5u + 9u + 9u);
    // Nested's array: 'd', count 3, encoding 0, 24 bytes, then the values.
    const size_t nested_at = 27 + 13 + 5 + 23;
    EXPECT_EQ(s.substr(nested_at + 13, 6), "Nested");
    EXPECT_EQ(s[nested_at + 19], 'd');
    EXPECT_EQ(u32(s, nested_at + 20), 3u);
    EXPECT_EQ(u32(s, nested_at + 24), 0u);
    EXPECT_EQ(u32(s, nested_at + 28), 24u);
    double second = 0;
    std::memcpy(&second, s.data() + nested_at + 32 + 8, 8);
    EXPECT_EQ(second, 2.0);
    std::vector<std::string> names;
    const size_t top_end = walk(s, 27, names);
    EXPECT_EQ(names, (std::vector<std::string>{"Alpha", "Nested", "Bare", "Beta"}));
    // The footer: 16-byte id, 4 zeros, padding to 16, the version, 120 zeros, 16-byte tail.
    const size_t padded = top_end + 20 + (16 - (top_end + 20) % 16);
    EXPECT_EQ(s.size(), padded + 4 + 120 + 16);
    EXPECT_EQ(u32(s, padded), 7400u);
    EXPECT_EQ(fbx_object_name("hip", "Model"), std::string("hip\0\1Model", 10));
}

TEST(FbxObjects, EulerXyzDegreesRebuildTheRotation) {
    std::mt19937 rng(19);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<glm::dquat> cases;
    for (int i = 0; i < 500; ++i) cases.push_back(glm::normalize(glm::dquat(u(rng), u(rng), u(rng), u(rng))));
    // Gimbal lock: y at +-90 degrees, with x and z turns.
    for (double y : {90.0, -90.0})
        cases.push_back(glm::angleAxis(glm::radians(25.0), glm::dvec3(0, 0, 1)) * glm::angleAxis(glm::radians(y), glm::dvec3(0, 1, 0)) *
                        glm::angleAxis(glm::radians(-40.0), glm::dvec3(1, 0, 0)));
    cases.push_back(glm::dquat(1, 0, 0, 0));
    double worst = 0.0;
    for (const glm::dquat& q : cases) {
        const glm::dvec3 e = glm::radians(fbx_euler_xyz_degrees(q));
        // FBX eEulerXYZ: R = Rz Ry Rx.
        const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), e.z, glm::dvec3(0, 0, 1)) * glm::rotate(glm::dmat4(1.0), e.y, glm::dvec3(0, 1, 0)) *
                             glm::rotate(glm::dmat4(1.0), e.x, glm::dvec3(1, 0, 0));
        const glm::dmat3 want = glm::mat3_cast(q);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, glm::length(glm::dvec3(r[c]) - want[c]));
    }
    EXPECT_LT(worst, 1e-7);  // the gimbal cases lose a few digits; the rest are near 1e-15
}

TEST(FbxExport, AssimpReadsBackTheVerticesJointsBindsAndWeights) {
    Scene scene = open_scene(bundled_sample("quadruped"));
    const Rig rig = build_scene_rig(scene).result.rig;
    const SkinWeights weights = bind_skin(scene.mesh, rig.skeleton);
    const std::string out = test::temp_dir() + "/q.fbx";
    const ExportReport report = export_scene(scene, rig, rest_pose(rig), weights, {}, out);
    EXPECT_EQ(report.joints, 40u);
    EXPECT_FALSE(report.project_in_file);

    // Assimp gives one vertex per triangle corner, in the file's corner order.
    const Mesh back = load_mesh(out);
    const Mesh& mesh = scene.mesh;
    ASSERT_EQ(back.vertex_count(), mesh.indices.size());
    float worst = 0.0f, worst_uv = 0.0f;
    for (size_t k = 0; k < mesh.indices.size(); ++k) {
        worst = std::max(worst, glm::distance(back.positions[k], mesh.positions[mesh.indices[k]]));
        if (!mesh.uvs.empty()) worst_uv = std::max(worst_uv, glm::distance(back.uvs[k], mesh.uvs[mesh.indices[k]]));
    }
    EXPECT_LT(worst, 1e-6f * rig.height);
    EXPECT_LT(worst_uv, 1e-6f);
    ASSERT_EQ(back.materials.size(), mesh.materials.size());
    EXPECT_EQ(back.materials[0].base_color, mesh.materials[0].base_color);

    // Assimp's bones are the joints a Cluster weights (an unweighted joint has none).
    const GltfSkin skin = read_assimp_skin(out);
    std::set<uint16_t> weighted;
    for (size_t i = 0; i < weights.weights.size(); ++i)
        if (weights.weights[i] > 0.0f) weighted.insert(weights.bones[i]);
    EXPECT_GT(weighted.size(), 30u);
    EXPECT_EQ(skin.names.size(), weighted.size());
    ASSERT_EQ(skin.weights.vertex_count(), back.vertex_count());
    // Each corner carries its vertex's weights, by joint name, and each bone's inverse bind.
    float worst_weight = 0.0f, worst_bind = 0.0f;
    for (size_t k = 0; k < mesh.indices.size(); ++k) {
        const uint32_t v = mesh.indices[k];
        std::map<std::string, float> want, got;
        for (int s = 0; s < weights.slots; ++s)
            if (weights.weights[v * weights.slots + s] > 0) want[rig.skeleton.joints[weights.bones[v * weights.slots + s]].name] += weights.weights[v * weights.slots + s];
        for (int s = 0; s < skin.weights.slots; ++s)
            if (skin.weights.weights[k * skin.weights.slots + s] > 0) got[skin.names[skin.weights.bones[k * skin.weights.slots + s]]] += skin.weights.weights[k * skin.weights.slots + s];
        EXPECT_EQ(want.size(), got.size());
        for (const auto& [name, w] : want) worst_weight = std::max(worst_weight, std::fabs(got[name] - w));
    }
    for (size_t j = 0; j < skin.names.size(); ++j) {
        const int joint = rig.skeleton.find(skin.names[j]);
        ASSERT_GE(joint, 0) << skin.names[j];
        const glm::mat4 want = glm::inverse(rig.skeleton.joints[joint].rest);
        for (int c = 0; c < 4; ++c) worst_bind = std::max(worst_bind, glm::length(skin.inverse_bind[j][c] - want[c]));
    }
    EXPECT_LT(worst_weight, 1e-6f);
    EXPECT_LT(worst_bind, 1e-5f);
}

namespace {

// The properties of a record, decoded: strings and integers as text and numbers, arrays as
// numbers (enough to read the take writer's records back).
struct Props {
    std::vector<std::string> strings;
    std::vector<int64_t> ints;
    std::vector<double> numbers;  // D scalars and every array's values, in order
};

Props decode(const FbxRecord& r) {
    Props p;
    const std::string& s = r.properties;
    size_t at = 0;
    while (at < s.size()) {
        const char type = s[at++];
        if (type == 'S') {
            const uint32_t n = u32(s, at);
            p.strings.push_back(s.substr(at + 4, n));
            at += 4 + n;
        } else if (type == 'I') {
            p.ints.push_back(int32_t(u32(s, at)));
            at += 4;
        } else if (type == 'L') {
            int64_t v = 0;
            std::memcpy(&v, s.data() + at, 8);
            p.ints.push_back(v);
            at += 8;
        } else if (type == 'D') {
            double v = 0;
            std::memcpy(&v, s.data() + at, 8);
            p.numbers.push_back(v);
            at += 8;
        } else {  // an array: count, encoding (0), bytes, values
            const uint32_t n = u32(s, at), bytes = u32(s, at + 8);
            for (uint32_t i = 0; i < n; ++i) {
                const char* v = s.data() + at + 12 + i * (bytes / n);
                // FBX arrays are unaligned in the file: copy each value out.
                if (type == 'f') p.numbers.push_back(unaligned<float>(v));
                if (type == 'd') p.numbers.push_back(unaligned<double>(v));
                if (type == 'i') p.numbers.push_back(unaligned<int32_t>(v));
                if (type == 'l') p.numbers.push_back(double(unaligned<int64_t>(v)));
            }
            at += 12 + bytes;
        }
    }
    return p;
}

const FbxRecord* child(const FbxRecord& r, const std::string& name) {
    for (const FbxRecord& c : r.children)
        if (c.name == name) return &c;
    return nullptr;
}

}  // namespace

TEST(FbxTakes, AMultiFrameClipIsKeyedAtItsFramesWithUnwoundAngles) {
    // One joint turning about Z through 180 degrees (170, 190, 210) while it moves along X.
    BakedClip clip{"turn", 30, {}, {}, {}};
    for (int f = 0; f < 3; ++f) {
        LocalPose frame;
        frame.local.push_back({glm::dvec3(f, 0, 0), glm::angleAxis(glm::radians(170.0 + 20.0 * f), glm::dvec3(0, 0, 1))});
        clip.frames.push_back(frame);
    }
    BakedClip held{"held", 30, {clip.frames[0]}, {}, {}};
    FbxObjects objects;
    const int64_t joint = 42;
    EXPECT_EQ(add_fbx_takes(objects, {clip, held}, {joint}), 2 * kFbxSecond / 30);
    EXPECT_EQ(objects.counts().at("AnimationStack"), 2);
    EXPECT_EQ(objects.counts().at("AnimationCurveNode"), 4);
    EXPECT_EQ(objects.counts().at("AnimationCurve"), 12);
    const FbxRecord all = objects.take_objects(), links = objects.take_connections();

    // Curve node -> (the model's property it drives); curve -> (its node, its axis).
    std::map<int64_t, std::string> node_property;
    std::map<int64_t, std::pair<int64_t, std::string>> curve_axis;
    for (const FbxRecord& c : links.children) {
        const Props p = decode(c);
        if (p.strings[0] != "OP") continue;
        if (p.ints[1] == joint) node_property[p.ints[0]] = p.strings[1];
        else curve_axis[p.ints[0]] = {p.ints[1], p.strings[1]};
    }
    EXPECT_EQ(node_property.size(), 4u);
    int checked = 0;
    for (const FbxRecord& o : all.children) {
        if (o.name != "AnimationCurve") continue;
        const auto [node, axis] = curve_axis.at(decode(o).ints[0]);
        const std::vector<double> times = decode(*child(o, "KeyTime")).numbers, values = decode(*child(o, "KeyValueFloat")).numbers;
        const int flags = int(decode(*child(o, "KeyAttrFlags")).numbers.at(0));
        if (times.size() == 1) {  // the held clip: one constant key at 0
            EXPECT_EQ(times[0], 0.0);
            EXPECT_EQ(flags, 0x2);
            continue;
        }
        ASSERT_EQ(times.size(), 3u);
        EXPECT_EQ(times[1], double(kFbxSecond / 30 + (kFbxSecond % 30 >= 15)));
        EXPECT_EQ(flags, 0x4);  // linear
        const std::string& property = node_property.at(node);
        if (property == "Lcl Rotation" && axis == "d|Z") {
            for (int f = 0; f < 3; ++f) EXPECT_NEAR(values[f], 170.0 + 20.0 * f, 1e-4);  // 190, not -170
            ++checked;
        }
        if (property == "Lcl Translation" && axis == "d|X") {
            for (int f = 0; f < 3; ++f) EXPECT_EQ(values[f], double(f));
            ++checked;
        }
    }
    EXPECT_EQ(checked, 2);
}
