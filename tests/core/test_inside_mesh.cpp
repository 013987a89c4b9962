// Point-in-mesh by voting rays: boxes with exact answers, open and overlapping surfaces, the
// bundled samples against the signed distance fields they were meshed from, artists' joints.
//
// Timing (Release, on the shared 2-core build machine, not asserted): building the InsideMesh of
// a 37k-triangle bundled sample takes 12-20 ms; one inside() query about 2 microseconds (random
// points in the bounds); a surface_distance within 1% of the height under 1 microsecond.
#include "core/geom/inside_mesh.h"
#include "core/geom/ray.h"
#include "core/project/scene.h"
#include "core/sample/sample_characters.h"
#include "support/test_support.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace {

// A closed box from -h to h (12 triangles, facing out), optionally offset.
rs::Mesh box(glm::vec3 h, glm::vec3 offset = glm::vec3(0.0f)) {
    rs::Mesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(offset + glm::vec3(i & 1 ? h.x : -h.x, i & 2 ? h.y : -h.y, i & 4 ? h.z : -h.z));
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

const glm::vec3 kHalf(0.5f);  // the unit box

rs::Mesh without_top(rs::Mesh m) {  // the +Y face is triangles 6 and 7 (vertices 2, 3, 6, 7)
    m.indices.erase(m.indices.begin() + 18, m.indices.begin() + 24);
    return m;
}

rs::Mesh merged(const rs::Mesh& a, const rs::Mesh& b) {
    rs::Mesh m = a;
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
    for (uint32_t i : b.indices) m.indices.push_back(base + i);
    return m;
}

int inside_votes(const rs::InsideMesh& m, glm::vec3 p) { return m.votes(p).inside; }

}  // namespace

TEST(InsideMesh, UnitBoxAllSixRaysAgree) {
    const rs::InsideMesh m(box(kHalf));
    EXPECT_EQ(m.triangle_count(), 12u);
    EXPECT_EQ(m.votes({0, 0, 0}).rays, 6);
    for (glm::vec3 p : {glm::vec3(0.0f), glm::vec3(0.49f, 0.3f, -0.2f), glm::vec3(-0.45f, -0.49f, 0.49f), glm::vec3(0.0f, 0.499f, 0.0f)}) {
        EXPECT_EQ(inside_votes(m, p), 6) << p.x << " " << p.y << " " << p.z;
        EXPECT_TRUE(m.inside(p));
    }
    for (glm::vec3 p : {glm::vec3(0.51f, 0.0f, 0.0f), glm::vec3(0.0f, -0.501f, 0.0f), glm::vec3(2.0f, 2.0f, 2.0f),
                        glm::vec3(0.3f, 0.3f, 0.6f), glm::vec3(-5.0f, 0.0f, 0.0f)}) {
        EXPECT_EQ(inside_votes(m, p), 0) << p.x << " " << p.y << " " << p.z;
        EXPECT_FALSE(m.inside(p));
    }
}

TEST(InsideMesh, SurfaceDistanceIsExactAndCapped) {
    const rs::InsideMesh m(box(kHalf));
    EXPECT_NEAR(m.surface_distance({0.8f, 0.0f, 0.0f}, 1.0f), 0.3f, 1e-6f);              // off a face
    EXPECT_NEAR(m.surface_distance({0.8f, 0.8f, 0.0f}, 1.0f), std::sqrt(0.18f), 1e-6f);  // off an edge
    EXPECT_NEAR(m.surface_distance({0.8f, 0.8f, 0.8f}, 1.0f), std::sqrt(0.27f), 1e-6f);  // off a corner
    EXPECT_NEAR(m.surface_distance({0.1f, 0.0f, 0.0f}, 1.0f), 0.4f, 1e-6f);              // from inside
    EXPECT_EQ(m.surface_distance({3.0f, 0.0f, 0.0f}, 1.0f), 1.0f);                       // none closer than the cap
    EXPECT_EQ(m.surface_distance({0.8f, 0.0f, 0.0f}, 0.2f), 0.2f);
}

// Within the tolerance of the skin is not outside; past it is; inside never is.
TEST(InsideMesh, OutsideByMoreThanTolerance) {
    const rs::InsideMesh m(box(kHalf));
    EXPECT_FALSE(m.outside_by_more_than({0.505f, 0.0f, 0.0f}, 0.01f));  // 5 mm out, 10 mm allowed
    EXPECT_FALSE(m.outside_by_more_than({0.509f, 0.2f, -0.3f}, 0.01f));
    EXPECT_TRUE(m.outside_by_more_than({0.52f, 0.0f, 0.0f}, 0.01f));
    EXPECT_TRUE(m.outside_by_more_than({0.508f, 0.508f, 0.0f}, 0.01f));  // 11.3 mm from the edge
    EXPECT_FALSE(m.outside_by_more_than({0.45f, 0.0f, 0.0f}, 0.01f));
    EXPECT_FALSE(m.outside_by_more_than({0.0f, 0.0f, 0.0f}, 0.0f));
}

// A box with its top face missing: the one ray of six that leaves through the hole is outvoted.
TEST(InsideMesh, OpenBoxIsInsideByMajority) {
    const rs::InsideMesh m(without_top(box(kHalf)));
    EXPECT_EQ(m.triangle_count(), 10u);
    EXPECT_EQ(inside_votes(m, {0.0f, 0.0f, 0.0f}), 5);
    EXPECT_TRUE(m.inside({0.0f, 0.0f, 0.0f}));
    EXPECT_EQ(inside_votes(m, {0.0f, -0.4f, 0.0f}), 5);  // far from the hole
    EXPECT_TRUE(m.inside({0.0f, -0.4f, 0.0f}));
    EXPECT_EQ(inside_votes(m, {0.0f, 0.45f, 0.0f}), 3);  // just under the hole: a tie is not inside
    EXPECT_FALSE(m.inside({0.0f, 0.45f, 0.0f}));
    EXPECT_EQ(inside_votes(m, {0.0f, 0.8f, 0.0f}), 1);  // above the hole, one ray falls through it
    EXPECT_FALSE(m.inside({0.0f, 0.8f, 0.0f}));
    EXPECT_EQ(inside_votes(m, {0.9f, 0.0f, 0.0f}), 0);
}

// Two closed parts overlapping (an eye in a head): in the overlap every ray crosses an even
// number of times, but the winding number is 2.
TEST(InsideMesh, OverlappingPartsCountByWinding) {
    const rs::InsideMesh m(merged(box(kHalf), box(kHalf, {0.5f, 0.0f, 0.0f})));
    EXPECT_EQ(inside_votes(m, {0.25f, 0.0f, 0.0f}), 6);  // in both
    EXPECT_EQ(inside_votes(m, {-0.25f, 0.1f, 0.0f}), 6);  // in the first only
    EXPECT_EQ(inside_votes(m, {0.9f, -0.1f, 0.2f}), 6);   // in the second only
    EXPECT_EQ(inside_votes(m, {1.1f, 0.0f, 0.0f}), 0);
    EXPECT_EQ(inside_votes(m, {0.25f, 0.6f, 0.0f}), 0);
}

// A part whose triangles all face inwards still has odd crossings (and winding -1).
TEST(InsideMesh, InwardFacingPartIsStillInside) {
    rs::Mesh m = box(kHalf);
    for (size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    const rs::InsideMesh inside(m);
    EXPECT_EQ(inside_votes(inside, {0.1f, 0.2f, 0.3f}), 6);
    EXPECT_EQ(inside_votes(inside, {0.1f, 0.2f, 0.7f}), 0);
}

TEST(InsideMesh, EmptyAndBrokenMeshesHoldNothing) {
    const rs::InsideMesh none;
    EXPECT_TRUE(none.empty());
    EXPECT_EQ(none.votes({0, 0, 0}).rays, 0);
    EXPECT_FALSE(none.inside({0, 0, 0}));
    EXPECT_FALSE(none.outside_by_more_than({0, 0, 0}, 0.01f));
    EXPECT_EQ(none.surface_distance({0, 0, 0}, 0.5f), 0.5f);
    const rs::InsideMesh unit(box(kHalf));
    const float nan = std::nanf(""), huge = 1e30f;
    EXPECT_EQ(unit.votes({nan, 0, 0}).inside, 0);
    EXPECT_EQ(unit.votes({huge, -huge, 0}).inside, 0);
    EXPECT_NEAR(unit.surface_distance({0.6f, 0, 0}, huge), 0.1f, 1e-6f);  // a huge cap scans it all, no overflow
    rs::Mesh broken = box(kHalf);
    broken.indices.insert(broken.indices.end(), {0, 1, 99, 2, 2, 3});  // an index out of range, a repeat
    EXPECT_EQ(rs::InsideMesh(broken).triangle_count(), 12u);
}

// The bundled samples were meshed from signed distance fields: away from the surface (more
// than 3 mm by the field, which is only approximately a distance near thin ellipsoids like the
// mitten hands, and more than 2 mm from the mesh) the mesh must give the field's answer.
TEST(InsideMesh, BundledSamplesAgreeWithTheirDistanceFields) {
    for (const std::string name : {"biped", "quadruped"}) {
        const rs::Scene scene = rs::open_scene(rs::bundled_sample(name));
        const rs::SdfShape shape = name == "biped" ? rs::sample_biped_shape() : rs::sample_quadruped_shape();
        const rs::InsideMesh m(scene.mesh);
        unsigned seed = 12345;
        auto next = [&seed] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0f; };
        int decided = 0, wrong = 0, in = 0;
        for (int i = 0; i < 20000; ++i) {
            const glm::vec3 p = scene.bounds.min + glm::vec3(next(), next(), next()) * scene.bounds.size();
            const float d = shape(p);
            if (std::fabs(d) < 0.003f || m.surface_distance(p, 0.002f) < 0.002f) continue;
            ++decided;
            in += d < 0.0f;
            wrong += (d < 0.0f) != m.inside(p);
        }
        EXPECT_EQ(wrong, 0) << name << ": of " << decided;
        EXPECT_GT(decided, 19000) << name;
        EXPECT_GT(in, 1000) << name;  // the sample is not all air
    }
}

// Rays that pass through a vertex of the surface (or within rounding of it) must still cross it
// once: off every 20th vertex of the bundled biped, 1 mm either way along each ray axis, the
// six rays of a point agree.
TEST(InsideMesh, RaysThroughVerticesStillAgree) {
    const rs::Scene scene = rs::open_scene(rs::bundled_sample("biped"));
    const rs::InsideMesh m(scene.mesh);
    int points = 0, split = 0, in = 0;
    for (size_t i = 0; i < scene.mesh.positions.size(); i += 20)
        for (const glm::vec3& axis : rs::InsideMesh::ray_axes())
            for (const float side : {-0.001f, 0.001f}) {
                const rs::InsideVotes v = m.votes(scene.mesh.positions[i] + side * axis);
                ++points;
                split += v.inside != 0 && v.inside != v.rays;
                in += v.inside == v.rays;
            }
    EXPECT_EQ(split, 0) << "of " << points;
    EXPECT_NEAR(in, points / 2, points / 10);  // one of each pair is inside, give or take the creases
}

// Along a ray out of the chest: just under the skin is inside, just over it is within tolerance,
// 2% of the height out is outside.
TEST(InsideMesh, NearTheSurfaceOfTheBipedSample) {
    const rs::Scene scene = rs::open_scene(rs::bundled_sample("biped"));
    const rs::InsideMesh m(scene.mesh);
    const float h = scene.bounds.size().y;
    const glm::vec3 chest(0.0f, 0.65f * h, scene.bounds.center().z);
    const glm::vec3 forward(0.0f, 0.0f, 1.0f);
    const std::vector<float> hits = rs::ray_hits(scene.mesh, rs::Ray{chest, forward});
    ASSERT_FALSE(hits.empty());
    const glm::vec3 skin = chest + hits[0] * forward;
    EXPECT_TRUE(m.inside(skin - 0.002f * h * forward));
    EXPECT_FALSE(m.inside(skin + 0.002f * h * forward));
    EXPECT_NEAR(m.surface_distance(skin + 0.002f * h * forward, 0.01f * h), 0.002f * h, 0.001f * h);
    EXPECT_FALSE(m.outside_by_more_than(skin + 0.005f * h * forward, 0.01f * h));
    EXPECT_TRUE(m.outside_by_more_than(skin + 0.02f * h * forward, 0.01f * h));
}

// Third-party characters: every deforming joint of the artist's skeleton is inside, including
// on the 30-piece Modular Men with open edges (clothes, hair), where one ray is outvoted.
TEST(InsideMesh, ArtistJointsAreInside) {
    for (const std::string name : {"CesiumMan", "Fox", "Quaternius_ModularMen_Casual"}) {
        RS_REQUIRE_SHARED_ASSET(glb, name + ".glb");
        const rs::Scene scene = rs::open_scene(glb);
        const rs::InsideMesh m(scene.mesh);
        nlohmann::json joints;
        std::ifstream(rs::test::shared_asset(name + ".joints.json")) >> joints;
        int count = 0, split = 0;
        for (const auto& j : joints.at("joints")) {
            if (!j.at("deforming").get<bool>()) continue;
            const glm::vec3 p(j["position"][0].get<float>(), j["position"][1].get<float>(), j["position"][2].get<float>());
            const rs::InsideVotes v = m.votes(p);
            EXPECT_TRUE(m.inside(p)) << name << " " << j["name"];
            ++count;
            split += v.inside != v.rays;
        }
        const int expected = name == "CesiumMan" ? 19 : name == "Fox" ? 22 : 48;
        EXPECT_EQ(count, expected) << name;
        EXPECT_EQ(split, name == "Quaternius_ModularMen_Casual" ? 1 : 0) << name;  // LowerLeg.L, 5 of 6
    }
}
