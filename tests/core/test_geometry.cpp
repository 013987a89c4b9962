// Axes, rays and the welded topology.
#include "core/base/names.h"
#include "core/geom/ray.h"
#include "core/mesh/axes.h"
#include "core/mesh/topology.h"

#include <gtest/gtest.h>
#include <stdexcept>

using namespace rs;

namespace {
// A closed axis-aligned box from -h to h (12 triangles, outward).
Mesh box(glm::vec3 h) {
    Mesh m;
    for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? h.x : -h.x, i & 2 ? h.y : -h.y, i & 4 ? h.z : -h.z);
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}
}  // namespace

TEST(Axes, ZUpFrontMinusYMapsToYUpFrontPlusZ) {
    const glm::mat3 r = axes_to_canonical(Axes{"-Y", "+Z"});
    EXPECT_EQ(r * glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));   // up -> +Y
    EXPECT_EQ(r * glm::vec3(0, -1, 0), glm::vec3(0, 0, 1));  // front -> +Z
    EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-6f);           // a rotation, not a mirror
    EXPECT_THROW(axes_to_canonical(Axes{"+Y", "+Y"}), std::invalid_argument);
    EXPECT_THROW(axes_to_canonical(Axes{"+W", "+Y"}), std::invalid_argument);
}

TEST(Ray, MiddleOfTheMeshUnderTheRay) {
    const Mesh m = box({0.2f, 1.0f, 0.1f});
    const auto mid = middle_under_ray(m, Ray{{0.05f, 0.3f, 5.0f}, {0, 0, -1}});
    ASSERT_TRUE(mid.has_value());
    EXPECT_NEAR(mid->z, 0.0f, 1e-6f);  // halfway between the front (z=0.1) and back (z=-0.1) hits
    EXPECT_NEAR(mid->x, 0.05f, 1e-6f);
    EXPECT_FALSE(middle_under_ray(m, Ray{{3.0f, 0.3f, 5.0f}, {0, 0, -1}}).has_value());
    // Through an edge shared by two triangles the surface still counts once.
    const auto diag = middle_under_ray(m, Ray{{0.0f, 0.0f, 5.0f}, {0, 0, -1}});
    ASSERT_TRUE(diag.has_value());
    EXPECT_NEAR(diag->z, 0.0f, 1e-6f);
}

TEST(Topology, WeldsSeamsAndKeepsNonManifoldFaces) {
    Mesh m = box({1, 1, 1});
    // Split vertex 0 as a UV seam would: a copy used by one triangle.
    m.positions.push_back(m.positions[0]);
    m.indices[0] = 8;
    // A fin: a third triangle on edge (1,3), which makes that edge non-manifold.
    m.positions.emplace_back(2.0f, 0.0f, 0.0f);
    m.indices.insert(m.indices.end(), {1, 3, 9});
    const Topology t = build_topology(m);
    EXPECT_EQ(t.welded_positions, 9u);  // 8 corners + the fin tip
    EXPECT_EQ(t.welded_of[8], t.welded_of[0]);
    EXPECT_EQ(t.nonmanifold_faces, 1u);
    EXPECT_EQ(t.mesh.n_faces(), 13u);  // nothing lost
    int pieces = 0;
    connected_components(t.mesh, pieces);
    EXPECT_EQ(pieces, 2);  // the fin, given its own vertices, is a separate piece
}

TEST(Names, SchemeParsesAndMirrors) {
    EXPECT_EQ(make_name(Side::Left, "elbow", NodeKind::Control), "L_elbow_ctrl");
    const auto parts = parse_name("R_index2_jnt");
    ASSERT_TRUE(parts.has_value());
    EXPECT_EQ(parts->side, Side::Right);
    EXPECT_EQ(parts->part, "index2");
    EXPECT_EQ(parts->kind, NodeKind::Joint);
    EXPECT_EQ(mirror_name("L_knee_wdg"), "R_knee_wdg");
    EXPECT_EQ(mirror_name("C_head_wdg"), "C_head_wdg");
    EXPECT_EQ(with_kind("L_knee_wdg", NodeKind::Joint), "L_knee_jnt");
    EXPECT_FALSE(parse_name("knee").has_value());
}
