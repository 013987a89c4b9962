// The fit's shape readers on small meshes made of boxes, where the right answer is known:
// appendages rising from a skull, a horizontal torso, arms that hang, a hanging tail.
#include "core/fit/follow_thin_limb.h"
#include "core/fit/hanging_arm.h"
#include "core/fit/head_appendages.h"
#include "core/fit/horizontal_torso.h"
#include "support/test_support.h"

#include <cmath>

namespace {

using namespace rs;

// Adds the closed surface of the box [lo, hi] (12 triangles) to `m`.
void add_box(Mesh& m, glm::vec3 lo, glm::vec3 hi) {
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) m.indices.insert(m.indices.end(), {b + f[0], b + f[1], b + f[2], b + f[0], b + f[2], b + f[3]});
}

// A box pair mirrored across X = 0: [lo, hi] on the left and its mirror image.
void add_pair(Mesh& m, glm::vec3 lo, glm::vec3 hi) {
    add_box(m, lo, hi);
    add_box(m, {-hi.x, lo.y, lo.z}, {-lo.x, hi.y, hi.z});
}

HeadAppendages appendages_of(const Mesh& m) {
    const MeshSlicer s(m);
    const float h = s.bounds().size().y;
    return find_head_appendages(s, 0.01f * h, 0.004f * s.diagonal());
}

TEST(FitShapes, EarsRisingFromASkullAreFollowedDownToIt) {
    Mesh m;
    add_box(m, {-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f});   // skull
    add_pair(m, {0.2f, 0.9f, -0.1f}, {0.4f, 1.6f, 0.1f});   // ears, 0.6 above it
    const HeadAppendages a = appendages_of(m);
    ASSERT_TRUE(a.found);
    EXPECT_NEAR(a.base, 1.0f, 0.02f);  // the last section above the skull's top
    ASSERT_GE(a.left.samples.size(), 30u);
    for (const LimbSample& s : a.left.samples) {
        EXPECT_NEAR(s.piece.centre.x, 0.3f, 1e-3f);
        EXPECT_NEAR(s.piece.centre.z, 0.0f, 1e-3f);
    }
    ASSERT_EQ(a.right.samples.size(), a.left.samples.size());
    EXPECT_NEAR(a.right.samples.back().piece.centre.x, -0.3f, 1e-3f);
}

TEST(FitShapes, NoChainForABareSkullABumpOrOneHorn) {
    Mesh bare;
    add_box(bare, {-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f});
    EXPECT_FALSE(appendages_of(bare).found);
    Mesh bumps = bare;  // 0.05 high on a 1.05 tall mesh: under kAppendageMinFraction
    add_pair(bumps, {0.2f, 0.9f, -0.1f}, {0.4f, 1.05f, 0.1f});
    EXPECT_FALSE(appendages_of(bumps).found);
    Mesh one = bare;
    add_box(one, {0.2f, 0.9f, -0.1f}, {0.4f, 1.6f, 0.1f});
    EXPECT_FALSE(appendages_of(one).found);
}

// A T-rex of boxes: legs to y 1.1 under a body from z -2.5 (tail) to 1.5 at y 1..1.6, a neck
// and head rising in front, small arms hanging from the body's front below it.
Mesh box_trex(bool with_arms) {
    Mesh m;
    add_pair(m, {0.2f, 0.0f, -0.3f}, {0.5f, 1.1f, 0.1f});    // legs
    add_box(m, {-0.45f, 1.0f, -2.5f}, {0.45f, 1.6f, 1.5f});  // body and tail
    add_box(m, {-0.25f, 1.4f, 1.2f}, {0.25f, 2.0f, 1.8f});   // neck and head
    if (with_arms) add_pair(m, {0.25f, 0.7f, 1.1f}, {0.35f, 1.05f, 1.2f});
    return m;
}

BodyParts parts_of(const MeshSlicer& s) {
    const BodyParts parts = find_body_parts(s);
    EXPECT_EQ(parts.kind, "biped");
    return parts;
}

TEST(FitShapes, AHorizontalBodyIsToldFromAnUprightOne) {
    const Mesh trex = box_trex(false);
    const MeshSlicer s(trex);
    const BodyParts parts = parts_of(s);
    ASSERT_EQ(parts.left_legs.size(), 1u);
    const float crotch = parts.left_legs[0].end_value;
    EXPECT_NEAR(crotch, 1.0f, 0.05f);
    EXPECT_TRUE(torso_is_horizontal(s, parts, crotch));
    bool found = false;
    const glm::vec3 mid = body_section_middle(s, parts.link, 0.0f, crotch, found);
    EXPECT_TRUE(found);
    EXPECT_NEAR(mid.y, 1.3f, 0.05f);  // halfway up the body over the legs
    Mesh upright;
    add_pair(upright, {0.2f, 0.0f, -0.3f}, {0.5f, 1.1f, 0.1f});
    add_box(upright, {-0.45f, 1.0f, -0.3f}, {0.45f, 2.2f, 0.2f});
    const MeshSlicer su(upright);
    const BodyParts pu = parts_of(su);
    ASSERT_EQ(pu.left_legs.size(), 1u);
    EXPECT_FALSE(torso_is_horizontal(su, pu, pu.left_legs[0].end_value));
}

TEST(FitShapes, SmallHangingArmsAreFollowedUpToTheBody) {
    const Mesh trex = box_trex(true);
    const MeshSlicer s(trex);
    const BodyParts parts = parts_of(s);
    ASSERT_EQ(parts.left_legs.size(), 1u);
    const float crotch = parts.left_legs[0].end_value;
    const std::vector<glm::vec3> left = find_hanging_arm(s, parts, crotch, 1.0f), right = find_hanging_arm(s, parts, crotch, -1.0f);
    ASSERT_GE(left.size(), 4u);
    ASSERT_EQ(right.size(), left.size());
    EXPECT_NEAR(left.back().y, 0.7f, 0.03f);  // the hand's end
    EXPECT_GT(left.front().y, 1.0f);          // the shoulder, above where the arm meets the body
    for (const glm::vec3& p : left) {
        EXPECT_NEAR(p.x, 0.3f, 1e-3f);
        EXPECT_NEAR(p.z, 1.15f, 1e-3f);
    }
    EXPECT_NEAR(right.front().x, -0.3f, 1e-3f);
    EXPECT_TRUE(find_hanging_arm(MeshSlicer(box_trex(false)), parts, crotch, 1.0f).empty());
}

// A rump with a tail that leaves its top going back, then hangs down: followed from a point
// halfway down the hanging part, the line runs from the tail's lower end up to the rump, cut
// across (never along) all the way.
TEST(FitShapes, AHangingTailIsFollowedFromItsEndToTheBody) {
    Mesh m;
    add_box(m, {-0.4f, 1.0f, -1.0f}, {0.4f, 2.0f, 1.0f});       // rump
    add_box(m, {-0.03f, 1.8f, -1.15f}, {0.03f, 1.9f, -0.95f});  // the tail's root, going back
    add_box(m, {-0.03f, 0.8f, -1.2f}, {0.03f, 1.9f, -1.1f});    // hanging down
    const MeshSlicer s(m);
    const ThinLimb tail = follow_thin_limb(s, {0.0f, 1.35f, -1.2f}, 0.02f, 0.005f, 2.5f, 200);
    ASSERT_TRUE(tail.joined);
    ASSERT_GE(tail.line.size(), 40u);
    EXPECT_NEAR(tail.line.front().y, 0.81f, 0.03f);  // the free end, below the start
    EXPECT_NEAR(tail.line.front().z, -1.15f, 0.01f);
    for (const glm::vec3& p : tail.line) {
        EXPECT_EQ(p.x, 0.0f);
        EXPECT_NEAR(p.z, -1.15f, 0.01f) << p.y;  // the hanging part's middle, cut across
    }
    for (size_t i = 1; i < tail.line.size(); ++i) EXPECT_GT(tail.line[i].y, tail.line[i - 1].y);
    // Up to where its horizontal section first reaches the rump (the root box enters it at 1.8).
    EXPECT_NEAR(tail.line.back().y, 1.8f, 0.025f);
}

}  // namespace
