// Two-bone rotate-plane IK: reach, bone lengths, the pole plane, stretch, lock, degenerate inputs.
#include "core/rig/two_bone_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rs;

namespace {

// A left arm at rest: shoulder, elbow slightly back, wrist; A = 0.30..., B = 0.28...
TwoBoneIkInput arm() {
    TwoBoneIkInput in;
    in.root = {0.2f, 1.4f, 0.0f};
    in.mid = in.root + glm::vec3(0.3f, 0.0f, -0.02f);
    in.end = in.mid + glm::vec3(0.28f, 0.0f, 0.02f);
    in.pole = in.mid + glm::vec3(0.0f, 0.0f, -0.5f);
    in.bend_hint = {0.0f, 0.0f, -1.0f};
    return in;
}

float upper(const TwoBoneIkInput& in) { return glm::distance(in.root, in.mid); }
float lower(const TwoBoneIkInput& in) { return glm::distance(in.mid, in.end); }
float chain(const TwoBoneIkInput& in) { return upper(in) + lower(in); }

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const TwoBoneIkOutput& o) {
    return finite(o.mid) && finite(o.end) && std::isfinite(o.upper_scale) && std::isfinite(o.lower_scale);
}

// Unit component of (pole - root) perpendicular to the root-target line.
glm::vec3 pole_side(const TwoBoneIkInput& in) {
    const glm::vec3 u = glm::normalize(in.target - in.root);
    const glm::vec3 p = in.pole - in.root;
    return glm::normalize(p - glm::dot(p, u) * u);
}

// Distance of p from the plane through root, target and pole.
float plane_distance(const TwoBoneIkInput& in, glm::vec3 p) {
    const glm::vec3 n = glm::normalize(glm::cross(in.target - in.root, in.pole - in.root));
    return std::abs(glm::dot(p - in.root, n));
}

// Distance of p from the line through a along the unit d.
float line_distance(glm::vec3 a, glm::vec3 d, glm::vec3 p) { return glm::length(glm::cross(p - a, d)); }

}  // namespace

TEST(TwoBoneIk, ReachableTargetReachedWithLengthsKeptInThePolePlane) {
    TwoBoneIkInput in = arm();
    const float C = chain(in);
    in.target = in.root + 0.8f * C * glm::normalize(glm::vec3(0.6f, -0.7f, 0.3f));
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    EXPECT_TRUE(o.reached);
    EXPECT_LT(glm::distance(o.end, in.target), 1e-5f * C);
    EXPECT_NEAR(glm::distance(in.root, o.mid), upper(in), 1e-5f * C);
    EXPECT_NEAR(glm::distance(o.mid, o.end), lower(in), 1e-5f * C);
    EXPECT_LT(plane_distance(in, o.mid), 1e-5f * C);
    // On the pole's side, and well off the line (0.8 C bends the elbow by tens of degrees).
    EXPECT_GT(glm::dot(o.mid - in.root, pole_side(in)), 0.2f * upper(in));
    EXPECT_EQ(o.upper_scale, 1.0f);
    EXPECT_EQ(o.lower_scale, 1.0f);
}

TEST(TwoBoneIk, FlippingThePoleFlipsTheMid) {
    TwoBoneIkInput in = arm();
    const float C = chain(in);
    in.target = in.root + glm::vec3(0.7f * C, 0.0f, 0.0f);
    const TwoBoneIkOutput back = solve_two_bone_ik(in);
    in.pole = in.root + glm::vec3(0.3f, 0.0f, 0.5f);  // in front now
    const TwoBoneIkOutput front = solve_two_bone_ik(in);
    EXPECT_LT(back.mid.z, in.root.z - 0.1f);
    EXPECT_GT(front.mid.z, in.root.z + 0.1f);
    EXPECT_NEAR(back.mid.z - in.root.z, -(front.mid.z - in.root.z), 1e-5f);  // mirror images
}

TEST(TwoBoneIk, UnreachableWithoutStretchIsTheStraightChainAimedAtTheTarget) {
    TwoBoneIkInput in = arm();
    const float C = chain(in);
    const glm::vec3 dir = glm::normalize(glm::vec3(0.2f, -1.0f, 0.4f));
    in.target = in.root + 2.0f * C * dir;
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    EXPECT_FALSE(o.reached);
    EXPECT_LT(glm::distance(o.end, in.root + C * dir), 1e-5f * C);
    EXPECT_LT(glm::distance(o.mid, in.root + upper(in) * dir), 1e-5f * C);  // on the segment
    EXPECT_LT(line_distance(in.root, dir, o.mid), 1e-6f * C);
    EXPECT_EQ(o.upper_scale, 1.0f);
    EXPECT_EQ(o.lower_scale, 1.0f);
}

TEST(TwoBoneIk, StretchReachesTheTargetWithBothBonesScaledByXOverC) {
    TwoBoneIkInput in = arm();
    in.stretch = true;
    const float C = chain(in);
    const glm::vec3 dir = glm::normalize(glm::vec3(1.0f, -0.3f, 0.1f));
    in.target = in.root + 1.5f * C * dir;
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    EXPECT_TRUE(o.reached);
    EXPECT_LT(glm::distance(o.end, in.target), 1e-5f * C);
    EXPECT_NEAR(o.upper_scale, 1.5f, 1e-5f);
    EXPECT_NEAR(o.lower_scale, 1.5f, 1e-5f);
    EXPECT_NEAR(glm::distance(in.root, o.mid), 1.5f * upper(in), 1e-5f * C);
    EXPECT_NEAR(glm::distance(o.mid, o.end), 1.5f * lower(in), 1e-5f * C);
    EXPECT_LT(line_distance(in.root, dir, o.mid), 1e-5f * C);  // straight
}

TEST(TwoBoneIk, NoStretchBelowTheChainLength) {
    TwoBoneIkInput in = arm();
    in.stretch = true;
    const float C = chain(in);
    for (float f : {0.5f, 0.9f, 0.999f}) {
        in.target = in.root + f * C * glm::normalize(glm::vec3(0.5f, -0.5f, 0.2f));
        const TwoBoneIkOutput o = solve_two_bone_ik(in);
        EXPECT_EQ(o.upper_scale, 1.0f) << f;
        EXPECT_EQ(o.lower_scale, 1.0f) << f;
        EXPECT_NEAR(glm::distance(in.root, o.mid), upper(in), 1e-5f * C) << f;
        EXPECT_NEAR(glm::distance(o.mid, o.end), lower(in), 1e-5f * C) << f;
        EXPECT_LT(glm::distance(o.end, in.target), 1e-5f * C) << f;
    }
}

TEST(TwoBoneIk, LockOnePutsTheMidOnThePoleExactly) {
    TwoBoneIkInput in = arm();
    const float C = chain(in);
    in.target = in.root + glm::vec3(0.3f, -0.6f, 0.2f);
    in.pole = in.root + glm::vec3(0.25f, -0.2f, -0.1f);
    in.lock = 1.0f;
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    EXPECT_EQ(o.mid, in.pole);
    EXPECT_EQ(o.end, in.target);
    EXPECT_TRUE(o.reached);
    EXPECT_NEAR(o.upper_scale, glm::distance(in.pole, in.root) / upper(in), 1e-6f);
    EXPECT_NEAR(o.lower_scale, glm::distance(in.target, in.pole) / lower(in), 1e-6f);

    // Half lock: halfway between the free solve and the pole.
    in.lock = 0.0f;
    const TwoBoneIkOutput free = solve_two_bone_ik(in);
    in.lock = 0.5f;
    const TwoBoneIkOutput half = solve_two_bone_ik(in);
    EXPECT_LT(glm::distance(half.mid, 0.5f * (free.mid + in.pole)), 1e-6f * C);
    EXPECT_GT(glm::distance(free.mid, in.pole), 0.05f);  // the blend really moved it
}

TEST(TwoBoneIk, LockBeatsStretchForAnUnreachableTarget) {
    TwoBoneIkInput in = arm();
    const float C = chain(in);
    in.stretch = false;
    in.target = in.root + glm::vec3(3.0f * C, 0.0f, 0.0f);
    in.pole = in.root + glm::vec3(1.5f * C, 0.0f, -0.1f);
    in.lock = 1.0f;
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    EXPECT_EQ(o.end, in.target);
    EXPECT_TRUE(o.reached);
    EXPECT_NEAR(o.upper_scale, glm::distance(in.pole, in.root) / upper(in), 1e-5f);
}

TEST(TwoBoneIk, TargetOnTheRootGivesNoNaN) {
    TwoBoneIkInput in = arm();
    in.target = in.root;
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    ASSERT_TRUE(finite(o));
    EXPECT_FALSE(o.reached);  // A != B: the root is closer than |A - B|
    EXPECT_NEAR(glm::distance(in.root, o.mid), upper(in), 1e-5f);
    EXPECT_NEAR(glm::distance(o.mid, o.end), lower(in), 1e-5f);
    EXPECT_NEAR(glm::distance(in.root, o.end), std::abs(upper(in) - lower(in)), 1e-5f);  // folded

    // Equal bones fold onto the root: reached, mid out towards the pole.
    in.end = in.mid + glm::vec3(upper(in), 0.0f, 0.0f);
    in.pole = in.root + glm::vec3(0.0f, 0.0f, -1.0f);
    const TwoBoneIkOutput eq = solve_two_bone_ik(in);
    ASSERT_TRUE(finite(eq));
    EXPECT_TRUE(eq.reached);
    EXPECT_LT(glm::distance(eq.end, in.root), 1e-5f);
    EXPECT_NEAR(glm::distance(in.root, eq.mid), upper(in), 1e-5f);
    EXPECT_GT(glm::dot(eq.mid - in.root, glm::vec3(0, 0, -1)), 0.99f * upper(in));
}

TEST(TwoBoneIk, PoleOnTheChainLineFallsBackToTheBendHint) {
    TwoBoneIkInput in = arm();
    const float C = chain(in);
    in.target = in.root + glm::vec3(0.7f * C, 0.0f, 0.0f);
    for (float t : {0.0f, 0.5f, 2.0f}) {
        in.pole = in.root + t * (in.target - in.root);  // on the line (t = 0: on the root)
        const TwoBoneIkOutput o = solve_two_bone_ik(in);
        ASSERT_TRUE(finite(o)) << t;
        EXPECT_LT(glm::distance(o.end, in.target), 1e-5f * C) << t;
        EXPECT_GT(glm::dot(o.mid - in.root, in.bend_hint), 0.2f * upper(in)) << t;
        EXPECT_NEAR(o.mid.y, in.root.y, 1e-5f * C) << t;  // in the plane of the hint
    }
    // No usable hint either (parallel to the line): the rest mid's side (-Z).
    in.pole = in.target;
    in.bend_hint = {1.0f, 0.0f, 0.0f};
    const TwoBoneIkOutput o = solve_two_bone_ik(in);
    ASSERT_TRUE(finite(o));
    EXPECT_LT(o.mid.z, in.root.z - 0.1f);
}

TEST(TwoBoneIk, DegenerateChainsGiveNoNaN) {
    TwoBoneIkInput in;
    in.root = in.mid = in.end = in.target = in.pole = {0.5f, 1.0f, 0.0f};
    in.bend_hint = {0.0f, 0.0f, 0.0f};
    for (bool stretch : {false, true}) {
        in.stretch = stretch;
        const TwoBoneIkOutput o = solve_two_bone_ik(in);
        ASSERT_TRUE(finite(o));
        EXPECT_EQ(o.mid, in.root);
        EXPECT_EQ(o.end, in.root);
    }
    // Zero-length chain, target elsewhere: rest positions, not reached.
    in.target = {1.0f, 1.0f, 0.0f};
    const TwoBoneIkOutput far = solve_two_bone_ik(in);
    ASSERT_TRUE(finite(far));
    EXPECT_FALSE(far.reached);
    EXPECT_EQ(far.end, in.end);

    // Zero-length upper bone: a one-bone chain of length B aimed at the target.
    TwoBoneIkInput one = arm();
    one.mid = one.root;
    const float B = lower(one);
    one.target = one.root + glm::vec3(0.0f, -3.0f, 0.0f);
    const TwoBoneIkOutput o1 = solve_two_bone_ik(one);
    ASSERT_TRUE(finite(o1));
    EXPECT_LT(glm::distance(o1.mid, one.root), 1e-6f);
    EXPECT_LT(glm::distance(o1.end, one.root + glm::vec3(0.0f, -B, 0.0f)), 1e-5f);

    // Non-finite target: rest positions, never NaN.
    TwoBoneIkInput bad = arm();
    bad.target = {std::nanf(""), 0.0f, 0.0f};
    const TwoBoneIkOutput ob = solve_two_bone_ik(bad);
    ASSERT_TRUE(finite(ob));
    EXPECT_FALSE(ob.reached);
}

TEST(TwoBoneIk, RandomSweepKeepsEveryInvariant) {
    std::mt19937 rng(20240611u);
    std::uniform_real_distribution<float> box(-1.6f, 1.6f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    TwoBoneIkInput in = arm();
    const float A = upper(in), B = lower(in), C = A + B;
    int reachable = 0, straight = 0, stretched = 0, folded = 0, bent = 0;
    for (int i = 0; i < 10000; ++i) {
        in.target = in.root + C * glm::vec3(box(rng), box(rng), box(rng));
        if (i % 50 == 0) in.target = in.root + (0.001f * C) * glm::vec3(box(rng), box(rng), box(rng));
        in.pole = in.root + C * glm::vec3(box(rng), box(rng), box(rng));
        in.stretch = unit(rng) < 0.5f;
        const TwoBoneIkOutput o = solve_two_bone_ik(in);
        ASSERT_TRUE(finite(o)) << i;
        const float X = glm::distance(in.target, in.root);
        const glm::vec3 u = glm::normalize(in.target - in.root);
        if (X > C) {
            const float s = in.stretch ? X / C : 1.0f;
            ASSERT_NEAR(o.upper_scale, s, 1e-5f) << i;
            ASSERT_NEAR(o.lower_scale, s, 1e-5f) << i;
            ASSERT_EQ(o.reached, in.stretch) << i;
            ASSERT_LT(glm::distance(o.end, in.root + s * C * u), 1e-5f * C) << i;
            ASSERT_LT(line_distance(in.root, u, o.mid), 1e-5f * C) << i;
            ASSERT_GT(glm::dot(o.mid - in.root, u), 0.0f) << i;  // on the segment, not behind
            in.stretch ? ++stretched : ++straight;
            continue;
        }
        ASSERT_EQ(o.upper_scale, 1.0f) << i;
        ASSERT_EQ(o.lower_scale, 1.0f) << i;
        ASSERT_NEAR(glm::distance(in.root, o.mid), A, 1e-5f * C) << i;
        ASSERT_NEAR(glm::distance(o.mid, o.end), B, 1e-5f * C) << i;
        if (X < std::abs(A - B)) {
            ASSERT_FALSE(o.reached) << i;
            ASSERT_NEAR(glm::distance(o.end, in.root), std::abs(A - B), 1e-5f * C) << i;
            ++folded;
            continue;
        }
        ASSERT_TRUE(o.reached) << i;
        ASSERT_LT(glm::distance(o.end, in.target), 1e-5f * C) << i;
        ++reachable;
        const glm::vec3 p = in.pole - in.root;
        if (glm::length(p - glm::dot(p, u) * u) < 1e-2f * C) continue;  // plane ill-defined
        ASSERT_LT(plane_distance(in, o.mid), 1e-5f * C) << i;
        ASSERT_GT(glm::dot(o.mid - in.root, pole_side(in)), -1e-6f * C) << i;
        ++bent;
    }
    // Every branch was exercised.
    EXPECT_GT(reachable, 1000);
    EXPECT_GT(bent, 1000);
    EXPECT_GT(straight, 1000);
    EXPECT_GT(stretched, 1000);
    EXPECT_GT(folded, 20);
}
