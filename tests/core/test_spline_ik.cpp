// Spline IK: joints on the Bezier curve at their arc lengths, stretch S = C / C0, extrapolation.
#include "core/rig/spline_ik.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace rs;

namespace {

// A spine from the hips to the chest, bowed backwards a little, with a sideways lean.
CubicBezier rest_spine() {
    CubicBezier c;
    c.p0 = {0.0f, 1.0f, 0.0f};
    c.p1 = {0.0f, 1.12f, -0.04f};
    c.p2 = {0.01f, 1.3f, -0.05f};
    c.p3 = {0.02f, 1.45f, 0.01f};
    return c;
}

// The curve sampled densely (an independent reference): points and cumulative polyline length.
struct Dense {
    std::vector<glm::vec3> p;
    std::vector<double> s;
};

Dense sample(const CubicBezier& c, int n = 200000) {
    Dense d;
    d.p.resize(n + 1);
    d.s.resize(n + 1);
    glm::dvec3 prev(c.p0);
    for (int i = 0; i <= n; ++i) {
        const double t = double(i) / n, u = 1.0 - t;
        const glm::dvec3 q = u * u * u * glm::dvec3(c.p0) + 3 * u * u * t * glm::dvec3(c.p1) +
                             3 * u * t * t * glm::dvec3(c.p2) + t * t * t * glm::dvec3(c.p3);
        d.p[i] = glm::vec3(q);
        d.s[i] = i == 0 ? 0.0 : d.s[i - 1] + glm::distance(prev, q);
        prev = q;
    }
    return d;
}

// Index of the dense sample nearest p.
size_t nearest(const Dense& d, glm::vec3 p) {
    size_t best = 0;
    float bd = 1e30f;
    for (size_t i = 0; i < d.p.size(); ++i) {
        const float e = glm::distance(d.p[i], p);
        if (e < bd) bd = e, best = i;
    }
    return best;
}

// Rest lengths: 5 joints along the rest curve at fractions 0.3, 0.25, 0.25, 0.2 of C0.
std::array<float, 4> rest_lengths(float c0) { return {0.3f * c0, 0.25f * c0, 0.25f * c0, 0.2f * c0}; }

}  // namespace

TEST(SplineIk, CurveLengthMatchesADenseSampling) {
    const CubicBezier c = rest_spine();
    const Dense d = sample(c);
    EXPECT_NEAR(bezier_length(c), d.s.back(), 1e-6 * d.s.back());
    // A straight curve with evenly spread handles is its chord.
    CubicBezier line{{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 3, 0}};
    EXPECT_NEAR(bezier_length(line), 3.0f, 1e-6f);
}

TEST(SplineIk, ParamAtLengthInvertsTheArcLength) {
    const CubicBezier c = rest_spine();
    const Dense d = sample(c);
    ArcLengthTable table;
    build_arc_length_table(c, table);
    const double L = d.s.back();
    for (int k = 0; k <= 20; ++k) {
        const double s = L * k / 20.0;
        const float t = bezier_param_at_length(c, table, float(s));
        const size_t i = size_t(std::lround(double(t) * (d.p.size() - 1)));
        EXPECT_NEAR(d.s[i], s, 1e-5 * L) << k;
    }
    EXPECT_EQ(bezier_param_at_length(c, table, -1.0f), 0.0f);  // clamped
    EXPECT_EQ(bezier_param_at_length(c, table, 10.0f), 1.0f);
}

TEST(SplineIk, RestChainSitsOnTheCurveAtItsRestLengths) {
    const CubicBezier c = rest_spine();
    const float c0 = bezier_length(c);
    const auto lengths = rest_lengths(c0);
    std::array<glm::vec3, 5> joints;
    std::array<float, 5> params;
    const SplineIkOutput o = solve_spline_ik({c, lengths, c0, false}, joints, params);
    ASSERT_EQ(o.joint_count, 5);
    EXPECT_EQ(o.stretch, 1.0f);
    EXPECT_FALSE(o.overshoot);
    const Dense d = sample(c);
    const double L = d.s.back();
    double prev_s = 0.0;
    for (int j = 0; j < 5; ++j) {
        const size_t i = nearest(d, joints[j]);
        EXPECT_LT(glm::distance(d.p[i], joints[j]), 1e-4 * L) << j;
        EXPECT_LT(glm::distance(bezier_point(c, params[j]), joints[j]), 1e-6f) << j;
        if (j > 0) {
            EXPECT_NEAR(d.s[i] - prev_s, lengths[j - 1], 1e-4 * L) << j;
        }
        prev_s = d.s[i];
    }
    EXPECT_LT(glm::distance(joints[0], c.p0), 1e-6f);
    EXPECT_LT(glm::distance(joints[4], c.p3), 1e-4f * c0);  // the chain spans the rest curve
}

TEST(SplineIk, StretchScalesEverySegmentByCOverC0) {
    const CubicBezier rest = rest_spine();
    const float c0 = bezier_length(rest);
    const auto lengths = rest_lengths(c0);
    CubicBezier posed = rest;  // the chest control pulled up and forward
    posed.p3 += glm::vec3(0.0f, 0.12f, 0.05f);
    posed.p2 += glm::vec3(0.0f, 0.12f, 0.05f);
    std::array<glm::vec3, 5> joints;
    const SplineIkOutput o = solve_spline_ik({posed, lengths, c0, true}, joints);
    const Dense d = sample(posed);
    const double C = d.s.back();
    EXPECT_NEAR(o.stretch, C / c0, 1e-5 * C / c0);
    EXPECT_GT(o.stretch, 1.15f);  // really stretched
    EXPECT_NEAR(o.curve_length, C, 1e-6 * C);
    double prev_s = 0.0;
    for (int j = 0; j < 5; ++j) {
        const size_t i = nearest(d, joints[j]);
        EXPECT_LT(glm::distance(d.p[i], joints[j]), 1e-4 * C) << j;
        if (j > 0) {
            EXPECT_NEAR(d.s[i] - prev_s, lengths[j - 1] * C / c0, 1e-4 * C) << j;
        }
        prev_s = d.s[i];
    }
    EXPECT_LT(glm::distance(joints[4], posed.p3), 1e-4f * c0);  // still spans the whole curve

    // Stretch off on the same curve: rest lengths, the last joint short of the chest.
    const SplineIkOutput off = solve_spline_ik({posed, lengths, c0, false}, joints);
    EXPECT_EQ(off.stretch, 1.0f);
    prev_s = 0.0;
    for (int j = 0; j < 5; ++j) {
        const size_t i = nearest(d, joints[j]);
        EXPECT_LT(glm::distance(d.p[i], joints[j]), 1e-4 * C) << j;
        if (j > 0) {
            EXPECT_NEAR(d.s[i] - prev_s, lengths[j - 1], 1e-4 * C) << j;
        }
        prev_s = d.s[i];
    }
    EXPECT_NEAR(C - prev_s, C - c0, 1e-4 * C);
}

TEST(SplineIk, ChainLongerThanTheCurveContinuesAlongTheEndTangent) {
    const CubicBezier rest = rest_spine();
    const float c0 = bezier_length(rest);
    const auto lengths = rest_lengths(c0);
    CubicBezier squashed = rest;  // chest pushed down towards the hips
    squashed.p3 -= glm::vec3(0.0f, 0.15f, 0.0f);
    squashed.p2 -= glm::vec3(0.0f, 0.12f, 0.0f);
    std::array<glm::vec3, 5> joints;
    const SplineIkOutput o = solve_spline_ik({squashed, lengths, c0, false}, joints);
    const float C = o.curve_length;
    ASSERT_LT(C, 0.8f * c0);
    EXPECT_TRUE(o.overshoot);
    EXPECT_EQ(o.stretch, 1.0f);
    const glm::vec3 tan = bezier_tangent(squashed, 1.0f);
    float a = 0.0f;
    for (int j = 0; j < 5; ++j) {
        if (j > 0) a += lengths[j - 1];
        if (a <= C) continue;
        // Past the end: on the tangent line through p3, at the remaining length.
        const glm::vec3 off = joints[j] - squashed.p3;
        EXPECT_NEAR(glm::length(off), a - C, 1e-5f) << j;
        EXPECT_LT(glm::length(glm::cross(off, tan)), 1e-5f) << j;
        EXPECT_GT(glm::dot(off, tan), 0.0f) << j;
    }
    EXPECT_NEAR(glm::distance(joints[3], joints[4]), lengths[3], 1e-5f);  // both past the end: straight
    // With stretch the same chain squashes onto the curve instead (S < 1).
    const SplineIkOutput on = solve_spline_ik({squashed, lengths, c0, true}, joints);
    EXPECT_FALSE(on.overshoot);
    EXPECT_LT(on.stretch, 0.8f);
    EXPECT_LT(glm::distance(joints[4], squashed.p3), 1e-4f * c0);
}

TEST(SplineIk, TangentIsTheUnitDerivativeWithFallbacks) {
    const CubicBezier c = rest_spine();
    for (float t : {0.0f, 0.3f, 0.77f, 1.0f}) {
        const glm::vec3 tan = bezier_tangent(c, t);
        EXPECT_NEAR(glm::length(tan), 1.0f, 1e-6f);
        const float h = 1e-3f;
        const glm::vec3 fd = bezier_point(c, std::min(t + h, 1.0f)) - bezier_point(c, std::max(t - h, 0.0f));
        EXPECT_GT(glm::dot(tan, glm::normalize(fd)), 0.9999f) << t;
    }
    // A handle on its end point: B'(1) = 0, the curve still arrives along p3 - p1.
    CubicBezier flat = c;
    flat.p2 = flat.p3;
    const glm::vec3 tan = bezier_tangent(flat, 1.0f);
    EXPECT_GT(glm::dot(tan, glm::normalize(flat.p3 - flat.p1)), 0.999f);
}

TEST(SplineIk, JointCountFollowsTheSmallerArrayAndDegenerateCurvesStayFinite) {
    const CubicBezier c = rest_spine();
    const float c0 = bezier_length(c);
    const auto lengths = rest_lengths(c0);
    std::array<glm::vec3, 3> few;
    EXPECT_EQ(solve_spline_ik({c, lengths, c0, true}, few).joint_count, 3);

    CubicBezier point;
    point.p0 = point.p1 = point.p2 = point.p3 = {0.0f, 1.0f, 0.0f};
    std::array<glm::vec3, 5> joints;
    for (bool stretch : {false, true}) {
        const SplineIkOutput o = solve_spline_ik({point, lengths, c0, stretch}, joints);
        ASSERT_EQ(o.joint_count, 5);
        EXPECT_EQ(o.curve_length, 0.0f);
        for (const glm::vec3& p : joints) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
        if (stretch) {
            EXPECT_EQ(o.stretch, 0.0f);
        }
    }
    // No rest length: stretch disabled.
    EXPECT_EQ(solve_spline_ik({c, lengths, 0.0f, true}, joints).stretch, 1.0f);
}
