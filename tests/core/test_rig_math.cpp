// Driven curves (finger attributes) and rotation math (Euler orders, aim frames, swing-twist,
// transform blending).
#include "core/rig/driven_curve.h"
#include "core/rig/evaluate.h"
#include "core/rig/rotation.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using namespace rs;

// ---- DrivenCurve ----------------------------------------------------------------------------

namespace {
// A finger joint's curl: crunch below zero, curl above, a mid key.
const std::array<DrivenKey, 4> kCurl{{{-30.0f, -15.0f}, {0.0f, 0.0f}, {45.0f, 50.0f}, {90.0f, 90.0f}}};

// Largest decrease between consecutive samples over [lo, hi] (0 for a non-decreasing curve).
float worst_decrease(const DrivenCurve& c, float lo, float hi) {
    float worst = 0.0f, prev = evaluate(c, lo);
    for (int i = 1; i <= 20000; ++i) {
        const float y = evaluate(c, lo + (hi - lo) * float(i) / 20000.0f);
        worst = std::max(worst, prev - y);
        prev = y;
    }
    return worst;
}
}  // namespace

TEST(DrivenCurve, KeysAreHitExactly) {
    for (float bias : {0.0f, 0.6f, -0.6f, 1.0f}) {
        const DrivenCurve c = make_driven_curve(kCurl, bias);
        for (const DrivenKey& k : kCurl) EXPECT_EQ(evaluate(c, k.x), k.y) << bias << " " << k.x;
    }
    // Unsorted keys are sorted first.
    const std::array<DrivenKey, 3> shuffled{{{90.0f, 90.0f}, {-30.0f, -15.0f}, {0.0f, 0.0f}}};
    const DrivenCurve c = make_driven_curve(shuffled);
    EXPECT_EQ(evaluate(c, -30.0f), -15.0f);
    EXPECT_EQ(evaluate(c, 0.0f), 0.0f);
    EXPECT_EQ(evaluate(c, 90.0f), 90.0f);
}

TEST(DrivenCurve, MonotoneForMonotoneKeysAtAnyBias) {
    // Steep then flat keys: unlimited Catmull-Rom-like slopes (doubled by the bias) would overshoot.
    const std::array<DrivenKey, 4> harsh{{{0.0f, 0.0f}, {10.0f, 80.0f}, {20.0f, 82.0f}, {90.0f, 90.0f}}};
    for (float bias : {-1.0f, -0.3f, 0.0f, 0.5f, 1.0f}) {
        EXPECT_LE(worst_decrease(make_driven_curve(kCurl, bias), -40.0f, 100.0f), 1e-5f) << bias;
        const DrivenCurve h = make_driven_curve(harsh, bias);
        EXPECT_LE(worst_decrease(h, 0.0f, 90.0f), 1e-5f) << bias;
        for (float x = 10.0f; x <= 20.0f; x += 0.01f) {  // between 80 and 82 only
            ASSERT_GE(evaluate(h, x), 80.0f) << bias << " " << x;
            ASSERT_LE(evaluate(h, x), 82.0f) << bias << " " << x;
        }
    }
}

TEST(DrivenCurve, NoOvershootAtAPeak) {
    const std::array<DrivenKey, 3> peak{{{0.0f, 0.0f}, {40.0f, 80.0f}, {90.0f, 60.0f}}};
    const DrivenCurve c = make_driven_curve(peak, 0.5f);
    float top = -1e9f;
    for (float x = 0.0f; x <= 90.0f; x += 0.01f) top = std::max(top, evaluate(c, x));
    EXPECT_EQ(top, 80.0f);  // the peak key is the maximum, nothing above it
    EXPECT_LE(worst_decrease(c, 0.0f, 40.0f), 1e-5f);
    EXPECT_GT(evaluate(c, 39.9f), 79.99f);  // flat at the peak (zero slope)
    EXPECT_GT(evaluate(c, 40.1f), 79.99f);
}

TEST(DrivenCurve, ClampedOutsideTheKeys) {
    const DrivenCurve c = make_driven_curve(kCurl, 0.3f);
    EXPECT_EQ(evaluate(c, -180.0f), -15.0f);
    EXPECT_EQ(evaluate(c, -30.001f), -15.0f);
    EXPECT_EQ(evaluate(c, 180.0f), 90.0f);
    EXPECT_EQ(evaluate(c, 1e9f), 90.0f);
    EXPECT_EQ(evaluate(c, std::nanf("")), -15.0f);
}

TEST(DrivenCurve, BiasBendsTheMiddleAwayFromLinear) {
    const std::array<DrivenKey, 2> two{{{0.0f, 0.0f}, {90.0f, 90.0f}}};
    EXPECT_NEAR(evaluate(make_driven_curve(two, 0.0f), 45.0f), 45.0f, 1e-4f);  // no bias: linear
    EXPECT_NEAR(evaluate(make_driven_curve(two, 0.5f), 45.0f), 56.25f, 1e-4f);  // 90 (1/2 + b/4)
    EXPECT_NEAR(evaluate(make_driven_curve(two, -0.5f), 45.0f), 33.75f, 1e-4f);
    // A base joint (leads) is ahead of a tip joint (follows) all along the curl.
    const DrivenCurve base = make_driven_curve(two, 0.6f), tip = make_driven_curve(two, -0.6f);
    for (float x = 5.0f; x < 90.0f; x += 5.0f) EXPECT_GT(evaluate(base, x), evaluate(tip, x) + 1.0f) << x;
}

TEST(DrivenCurve, NegativeKeysLeadAwayFromRestToo) {
    const std::array<DrivenKey, 3> keys{{{-90.0f, -45.0f}, {0.0f, 0.0f}, {90.0f, 90.0f}}};
    const DrivenCurve c = make_driven_curve(keys, 0.5f);
    EXPECT_LT(evaluate(c, -45.0f), -22.5f - 1.0f);  // further from rest than linear
    EXPECT_GT(evaluate(c, 45.0f), 45.0f + 1.0f);
    EXPECT_LE(worst_decrease(c, -90.0f, 90.0f), 1e-5f);
}

TEST(DrivenCurve, BadKeysAreRejected) {
    const std::array<DrivenKey, 2> dup{{{10.0f, 0.0f}, {10.0f, 5.0f}}};
    EXPECT_THROW(make_driven_curve(dup), std::invalid_argument);
    const std::array<DrivenKey, 5> many{};
    EXPECT_THROW(make_driven_curve(many), std::invalid_argument);
    const std::array<DrivenKey, 2> nan{{{0.0f, 0.0f}, {std::nanf(""), 5.0f}}};
    EXPECT_THROW(make_driven_curve(nan), std::invalid_argument);
    EXPECT_EQ(evaluate(DrivenCurve{}, 3.0f), 0.0f);
    const std::array<DrivenKey, 1> one{{{5.0f, 7.0f}}};
    EXPECT_EQ(evaluate(make_driven_curve(one), -100.0f), 7.0f);
}

// ---- Rotation --------------------------------------------------------------------------------

namespace {
constexpr RotateOrder kOrders[] = {RotateOrder::XYZ, RotateOrder::YZX, RotateOrder::ZXY,
                                   RotateOrder::XZY, RotateOrder::YXZ, RotateOrder::ZYX};
// Axes of each order, first applied to last.
constexpr int kAxes[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};

glm::mat3 axis_rotation(int axis, float deg) {
    glm::vec3 a(0.0f);
    a[axis] = 1.0f;
    return glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(deg), a));
}

float max_abs_diff(const glm::mat3& a, const glm::mat3& b) {
    float m = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
    return m;
}

// Angle in degrees between two rotations (0 when q and -q).
// (atan2 of the relative rotation's vector part: accurate for small angles, unlike acos.)
float angle_between(const glm::quat& a, const glm::quat& b) {
    const glm::quat d = glm::conjugate(a) * b;
    return glm::degrees(2.0f * std::atan2(glm::length(glm::vec3(d.x, d.y, d.z)), std::abs(d.w)));
}

const glm::mat3 kMirror(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));  // x -> -x
}  // namespace

TEST(Rotation, XyzIsRzRyRxAndEveryOrderIsItsProduct) {
    const glm::vec3 e(30.0f, -50.0f, 70.0f);
    const glm::mat3 rzryrx = axis_rotation(2, e.z) * axis_rotation(1, e.y) * axis_rotation(0, e.x);
    EXPECT_LT(max_abs_diff(glm::mat3_cast(euler_to_quat(e, RotateOrder::XYZ)), rzryrx), 1e-6f);
    // A vector: X first, so (1,0,0) is unchanged by Rx, then turned by Ry and Rz.
    const glm::vec3 v = euler_to_quat(glm::vec3(90, 90, 0), RotateOrder::XYZ) * glm::vec3(0, 1, 0);
    EXPECT_LT(glm::distance(v, glm::vec3(1, 0, 0)), 1e-6f);  // Rx: Y->Z, Ry: Z->X
    for (int o = 0; o < 6; ++o) {
        const int* ax = kAxes[o];
        const glm::mat3 m = axis_rotation(ax[2], e[ax[2]]) * axis_rotation(ax[1], e[ax[1]]) *
                            axis_rotation(ax[0], e[ax[0]]);
        EXPECT_LT(max_abs_diff(glm::mat3_cast(euler_to_quat(e, kOrders[o])), m), 1e-6f) << o;
    }
    // The orders really differ.
    EXPECT_GT(angle_between(euler_to_quat(e, RotateOrder::XYZ), euler_to_quat(e, RotateOrder::ZYX)), 10.0f);
}

TEST(Rotation, EveryOrderRoundTripsAwayFromGimbal) {
    std::mt19937 rng(7u);
    std::uniform_real_distribution<float> outer(-179.0f, 179.0f), middle(-75.0f, 75.0f), jitter(-20.0f, 20.0f);
    for (int o = 0; o < 6; ++o) {
        const int mid_axis = kAxes[o][1];
        float worst = 0.0f;
        for (int i = 0; i < 2000; ++i) {
            glm::vec3 e(outer(rng), outer(rng), outer(rng));
            e[mid_axis] = middle(rng);
            const glm::quat q = euler_to_quat(e, kOrders[o]);
            // Previous frame's angles near the answer: the nearest solution is the answer itself.
            const glm::vec3 prev = e + glm::vec3(jitter(rng), jitter(rng), jitter(rng));
            const glm::vec3 back = quat_to_euler(q, kOrders[o], prev);
            for (int a = 0; a < 3; ++a) worst = std::max(worst, std::abs(back[a] - e[a]));
            // Without a hint the result is still the same rotation.
            ASSERT_LT(angle_between(euler_to_quat(quat_to_euler(q, kOrders[o]), kOrders[o]), q), 1e-3f);
        }
        EXPECT_LT(worst, 1e-4f) << "order " << o;
    }
}

TEST(Rotation, QuatToEulerFollowsThePreviousAngles) {
    const glm::vec3 e(20.0f, 30.0f, 40.0f);
    const glm::quat q = euler_to_quat(e, RotateOrder::XYZ);
    // Whole turns are kept: an animation curve that went past 180 continues.
    const glm::vec3 turned = quat_to_euler(q, RotateOrder::XYZ, e + glm::vec3(355.0f, 0.0f, -362.0f));
    EXPECT_LT(glm::distance(turned, e + glm::vec3(360.0f, 0.0f, -360.0f)), 1e-4f);
    // The other solution (a + 180, 180 - b, c + 180) when the previous angles are near it.
    const glm::vec3 other(200.0f, 150.0f, 220.0f);
    const glm::vec3 got = quat_to_euler(q, RotateOrder::XYZ, other + glm::vec3(3.0f, -4.0f, 2.0f));
    EXPECT_LT(glm::distance(got, other), 1e-4f);
    EXPECT_LT(angle_between(euler_to_quat(other, RotateOrder::XYZ), q), 1e-3f);
}

TEST(Rotation, GimbalLockKeepsTheFirstAngleAndTheRotation) {
    for (int o = 0; o < 6; ++o) {
        glm::vec3 e(25.0f, -35.0f, 15.0f);
        e[kAxes[o][1]] = 90.0f;
        const glm::quat q = euler_to_quat(e, kOrders[o]);
        const glm::vec3 back = quat_to_euler(q, kOrders[o], e);
        ASSERT_TRUE(std::isfinite(back.x + back.y + back.z));
        EXPECT_LT(angle_between(euler_to_quat(back, kOrders[o]), q), 1e-3f) << o;
        EXPECT_NEAR(back[kAxes[o][1]], 90.0f, 1e-3f) << o;
    }
    // Zero and unnormalized quaternions.
    EXPECT_LT(glm::length(quat_to_euler(glm::quat(0, 0, 0, 0), RotateOrder::XYZ)), 1e-6f);
    const glm::quat q = euler_to_quat(glm::vec3(10, 20, 30), RotateOrder::YXZ);
    EXPECT_LT(glm::distance(quat_to_euler(3.0f * q, RotateOrder::YXZ), glm::vec3(10, 20, 30)), 1e-4f);
}

TEST(Rotation, AimFrameIsOrthonormalRightHandedAlongTheAim) {
    std::mt19937 rng(11u);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        const glm::vec3 origin(u(rng), u(rng), u(rng)), aim(u(rng), u(rng), u(rng)), up(u(rng), u(rng), u(rng));
        if (glm::length(aim) < 0.1f || glm::length(glm::cross(glm::normalize(aim), up)) < 0.1f) continue;
        for (float sign : {1.0f, -1.0f}) {
            const glm::mat4 f = aim_frame(origin, aim, up, sign);
            const glm::mat3 r(f);
            ASSERT_LT(max_abs_diff(glm::transpose(r) * r, glm::mat3(1.0f)), 1e-6f);
            ASSERT_NEAR(glm::determinant(r), 1.0f, 1e-6f);
            ASSERT_LT(glm::distance(r[0], sign * glm::normalize(aim)), 1e-6f);
            ASSERT_LT(glm::distance(r[2], glm::normalize(glm::cross(aim, up))), 1e-6f);
            ASSERT_GT(sign * glm::dot(r[1], up), 0.0f);  // Y leans towards the hint (sign +1)
            ASSERT_EQ(glm::vec3(f[3]), origin);
        }
    }
    // Up parallel to the aim, and no aim at all: still a rotation.
    for (const glm::vec3& aim : {glm::vec3(0, 2, 0), glm::vec3(0, 0, 0)}) {
        const glm::mat3 r(aim_frame(glm::vec3(0), aim, glm::vec3(0, 1, 0), 1.0f));
        EXPECT_LT(max_abs_diff(glm::transpose(r) * r, glm::mat3(1.0f)), 1e-6f);
        EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-6f);
    }
    EXPECT_LT(glm::distance(glm::mat3(aim_frame(glm::vec3(0), glm::vec3(0, 2, 0), glm::vec3(0, 1, 0)))[0],
                            glm::vec3(0, 1, 0)), 1e-6f);
}

TEST(Rotation, BehaviourMirroredFramesMoveAsMirrorImages) {
    std::mt19937 rng(3u);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), deg(-120.0f, 120.0f);
    const std::vector<std::array<glm::vec3, 3>> cases = {
        {glm::vec3(0.2f, 1.4f, 0.0f), glm::vec3(1.0f, -0.1f, -0.05f), glm::vec3(0.0f, 0.0f, 1.0f)},  // arm
        {glm::vec3(0.1f, 0.9f, 0.0f), glm::vec3(0.05f, -1.0f, 0.02f), glm::vec3(0.0f, 0.0f, -1.0f)},  // leg
        {glm::vec3(0.3f, 1.0f, 0.1f), glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)},  // fallback
        {glm::vec3(0.3f, 1.0f, 0.1f), glm::vec3(0.0f, 0.2f, 1.0f), glm::vec3(0.0f, 0.2f, 1.0f)},  // fallback X
    };
    for (const auto& [o, aim, up] : cases) {
        const glm::mat4 left = aim_frame(o, aim, up, 1.0f);
        const glm::mat4 right = aim_frame(kMirror * o, kMirror * aim, kMirror * up, -1.0f);
        EXPECT_LT(max_abs_diff(glm::mat3(right), -kMirror * glm::mat3(left)), 1e-6f);
        // Same rotation numbers on both sides; a child offset v on the left is -v on the right.
        for (int i = 0; i < 50; ++i) {
            const glm::vec3 e(deg(rng), deg(rng), deg(rng)), v(u(rng), u(rng), u(rng));
            const glm::mat4 r = glm::mat4_cast(euler_to_quat(e, RotateOrder::XZY));
            const glm::vec3 pl(left * r * glm::vec4(v, 1.0f)), pr(right * r * glm::vec4(-v, 1.0f));
            ASSERT_LT(glm::distance(pr, kMirror * pl), 1e-5f);
        }
    }
    // Without the sign the right frame is not the mirror (the check can fail).
    const glm::mat4 left = aim_frame(glm::vec3(0.2f, 1.4f, 0.0f), {1, 0, 0}, {0, 0, 1}, 1.0f);
    const glm::mat4 wrong = aim_frame(glm::vec3(-0.2f, 1.4f, 0.0f), {-1, 0, 0}, {0, 0, 1}, 1.0f);
    EXPECT_GT(max_abs_diff(glm::mat3(wrong), -kMirror * glm::mat3(left)), 0.5f);
}

TEST(Rotation, SwingTwistRecomposesWithTheTwistAboutTheAxis) {
    std::mt19937 rng(5u);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 1000; ++i) {
        const glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
        const glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        const SwingTwist st = swing_twist(q, axis);
        const glm::quat back = st.swing * st.twist;
        ASSERT_LT(glm::length(glm::vec4(back.x - q.x, back.y - q.y, back.z - q.z, back.w - q.w)), 1e-6f);
        const glm::vec3 tv(st.twist.x, st.twist.y, st.twist.z), sv(st.swing.x, st.swing.y, st.swing.z);
        ASSERT_LT(glm::length(glm::cross(tv, axis)), 1e-6f);  // twist is about the axis
        ASSERT_LT(std::abs(glm::dot(sv, axis)), 1e-6f);       // swing has no twist component
        // The twist angle, rebuilt about the axis, is the twist.
        ASSERT_LT(angle_between(glm::angleAxis(glm::radians(st.twist_deg), axis), st.twist), 1e-2f);
    }
    // A known split: twist 40 deg about X after a 60 deg swing about Z.
    const glm::quat twist = glm::angleAxis(glm::radians(40.0f), glm::vec3(1, 0, 0));
    const glm::quat swing = glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 0, 1));
    const SwingTwist st = swing_twist(swing * twist, glm::vec3(2, 0, 0));
    EXPECT_NEAR(st.twist_deg, 40.0f, 1e-4f);
    EXPECT_LT(angle_between(st.swing, swing), 1e-3f);
    EXPECT_NEAR(swing_twist(glm::angleAxis(glm::radians(-150.0f), glm::vec3(1, 0, 0)), {1, 0, 0}).twist_deg,
                -150.0f, 1e-3f);
    // The axis turned by 180 deg: no twist, the whole rotation is swing.
    const SwingTwist flip = swing_twist(glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0)), {1, 0, 0});
    EXPECT_EQ(flip.twist_deg, 0.0f);
    EXPECT_LT(angle_between(flip.twist, glm::quat(1, 0, 0, 0)), 1e-3f);
}

TEST(Rotation, BlendLerpsTranslationAndSlerpsTheShortWay) {
    RigidTransform a, b;
    a.translation = {0.0f, 1.0f, 0.0f};
    b.translation = {1.0f, 3.0f, -2.0f};
    b.rotation = glm::angleAxis(glm::radians(170.0f), glm::vec3(0, 1, 0));
    const RigidTransform h = blend(a, b, 0.5f);
    EXPECT_LT(glm::distance(h.translation, glm::vec3(0.5f, 2.0f, -1.0f)), 1e-6f);
    EXPECT_NEAR(angle_between(h.rotation, a.rotation), 85.0f, 1e-3f);
    EXPECT_NEAR(angle_between(h.rotation, b.rotation), 85.0f, 1e-3f);
    // -q is the same rotation: the blend must not go the long way round (95 deg).
    RigidTransform nb = b;
    nb.rotation = -b.rotation;
    EXPECT_LT(angle_between(blend(a, nb, 0.5f).rotation, h.rotation), 1e-3f);
    EXPECT_LT(angle_between(blend(a, b, 0.0f).rotation, a.rotation), 1e-3f);
    EXPECT_LT(angle_between(blend(a, b, 1.0f).rotation, b.rotation), 1e-3f);
    EXPECT_EQ(blend(a, b, 0.0f).translation, a.translation);
    EXPECT_EQ(blend(a, b, 2.0f).translation, b.translation);  // clamped
    // Through matrices and back.
    const RigidTransform m = to_rigid(glm::scale(to_mat4(b), glm::vec3(2.0f)));
    EXPECT_EQ(m.translation, b.translation);
    EXPECT_LT(angle_between(m.rotation, b.rotation), 1e-3f);
}
