// Guide checks: the default placements on the bundled samples, then one thing broken at a time.
//
// Timing (Release, on the shared 2-core build machine, not asserted): make_guide_context on a
// 37k-triangle sample takes 12-20 ms, once per mesh; check_guides with that context takes about
// 0.1 ms on the 76-widget biped and 0.04 ms on the quadruped, far under the 5 ms a drag allows.
#include "core/fit/place_template.h"
#include "core/geom/ray.h"
#include "core/project/scene.h"
#include "core/rig/guide_checks.h"
#include "support/test_support.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

namespace {

using Issues = std::vector<rs::GuideIssue>;
using Summary = std::vector<std::string>;

// "kind widget" of every issue, sorted: the whole result as one comparable value.
Summary summary(const Issues& issues) {
    Summary out;
    for (const rs::GuideIssue& i : issues) out.push_back(i.kind + " " + i.widget);
    std::sort(out.begin(), out.end());
    return out;
}

const rs::GuideIssue* find_issue(const Issues& issues, const std::string& kind, const std::string& widget) {
    for (const rs::GuideIssue& i : issues)
        if (i.kind == kind && i.widget == widget) return &i;
    return nullptr;
}

// A bundled sample opened as the app opens it, with its guide context, built once.
struct Sample {
    rs::Scene scene;
    rs::GuideContext context;
    rs::WidgetSet defaults;  // the template as placed, before any move
    float height = 0.0f;
};

const Sample& sample(const std::string& name) {
    static std::map<std::string, std::unique_ptr<Sample>> cache;
    auto& s = cache[name];
    if (!s) {
        s = std::make_unique<Sample>();
        rs::OpenOptions bounds_only;
        bounds_only.fit = false;  // the checks are tested from the bounds placement, one thing broken at a time
        s->scene = rs::open_scene(rs::bundled_sample(name), bounds_only);
        s->context = rs::make_guide_context(s->scene.mesh);
        s->defaults = s->scene.project.widgets;
        s->height = s->scene.bounds.size().y;
    }
    return *s;
}

const glm::vec3& at(const rs::WidgetSet& w, const std::string& name) {
    const int i = w.find(name);
    EXPECT_GE(i, 0) << name;
    return w.widgets.at(i < 0 ? 0 : i).position;
}

void move(rs::WidgetSet& w, const std::string& name, const glm::vec3& p) {
    ASSERT_GE(w.find(name), 0) << name;
    w.move(w.find(name), p);
}

// The geometric checks alone (no mesh): on a default placement they find nothing.
Issues check_shape(const Sample& s, const rs::WidgetSet& w) { return rs::check_guides(w, nullptr, s.scene.bounds, &s.defaults); }

// The point at distance h from the middle of a-b, across the line in direction `side`.
glm::vec3 off_line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& side, float h) {
    const glm::vec3 u = glm::normalize(b - a);
    return 0.5f * (a + b) + h * glm::normalize(side - glm::dot(side, u) * u);
}

float tan_deg(float degrees) { return std::tan(degrees / 57.29577951f); }

}  // namespace

// The bundled biped's hand is a mitten 0.10 H long; the template has five fingers. The index
// finger's middle joints and the middle finger's last joint stick out of the mitten by 1.2-2%
// of the height (the sample's distance field agrees: 1.0-1.7%), so they are reported, on both
// sides. Fingertips are further out but are ends, which may sit on the skin. Nothing else.
TEST(GuideChecks, DefaultBipedOnlyHasFingersOutOfTheMitten) {
    const Sample& s = sample("biped");
    const Issues issues = rs::check_guides(s.scene.project.widgets, &s.context, s.scene.bounds, &s.defaults);
    EXPECT_EQ(summary(issues), (Summary{"outside_mesh L_index2_wdg", "outside_mesh L_index3_wdg", "outside_mesh L_middle3_wdg",
                                        "outside_mesh R_index2_wdg", "outside_mesh R_index3_wdg", "outside_mesh R_middle3_wdg"}));
    EXPECT_FALSE(rs::has_guide_errors(issues));
    EXPECT_TRUE(check_shape(s, s.scene.project.widgets).empty());
}

TEST(GuideChecks, DefaultQuadrupedHasNoIssues) {
    const Sample& s = sample("quadruped");
    EXPECT_EQ(summary(rs::check_guides(s.scene.project.widgets, &s.context, s.scene.bounds, &s.defaults)), Summary{});
}

// The elbow on the shoulder-wrist line: the bend direction is unknown. Mirroring moves the
// right elbow onto its line too, so both are reported; with mirroring off only the left.
TEST(GuideChecks, ElbowOnTheLineIsAStraightLimb) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    const glm::vec3 shoulder = at(w, "L_shoulder_wdg"), wrist = at(w, "L_wrist_wdg");
    move(w, "L_elbow_wdg", 0.5f * (shoulder + wrist));
    const Issues issues = check_shape(s, w);
    EXPECT_EQ(summary(issues), (Summary{"straight_limb L_elbow_wdg", "straight_limb R_elbow_wdg"}));
    const rs::GuideIssue* left = find_issue(issues, "straight_limb", "L_elbow_wdg");
    ASSERT_NE(left, nullptr);
    EXPECT_EQ(left->message, "L_elbow_wdg is in line with L_shoulder_wdg and L_wrist_wdg (bend 0.0 degrees): the build will use "
                             "the template's bend direction");
    EXPECT_EQ(left->fix, "bend the elbow (L_elbow_wdg) slightly towards its natural bend");
    EXPECT_EQ(left->severity, rs::GuideSeverity::Warning);

    rs::WidgetSet one = s.defaults;
    one.mirror.enabled = false;
    move(one, "L_elbow_wdg", 0.5f * (shoulder + wrist));
    EXPECT_EQ(summary(check_shape(s, one)), Summary{"straight_limb L_elbow_wdg"});
}

// Halfway along the line and h across it, the bend is 2 atan(h / (L/2)): 2.5 degrees is
// straight, 3.5 degrees is not.
TEST(GuideChecks, StraightLimbThresholdIsThreeDegrees) {
    const Sample& s = sample("biped");
    const glm::vec3 hip = at(s.defaults, "L_hip_wdg"), ankle = at(s.defaults, "L_ankle_wdg");
    const float half = 0.5f * glm::length(ankle - hip);
    for (const float bend : {2.5f, 3.5f}) {
        rs::WidgetSet w = s.defaults;
        move(w, "L_knee_wdg", off_line(hip, ankle, {0, 0, 1}, half * tan_deg(0.5f * bend)));
        const Issues issues = check_shape(s, w);
        if (bend < rs::kStraightDegrees) {
            EXPECT_EQ(summary(issues), (Summary{"straight_limb L_knee_wdg", "straight_limb R_knee_wdg"}));
            EXPECT_NE(issues.at(0).message.find("(bend 2.5 degrees)"), std::string::npos) << issues.at(0).message;
        } else {
            EXPECT_EQ(summary(issues), Summary{});
        }
    }
}

// A finger is straight when its first and last bones are parallel; one issue per finger, at
// its second joint.
TEST(GuideChecks, StraightFingerIsAStraightLimb) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    const glm::vec3 base = at(w, "L_index1_wdg"), dir = glm::normalize(at(w, "L_index2_wdg") - base);
    move(w, "L_index2_wdg", base + 0.024f * dir);
    move(w, "L_index3_wdg", base + 0.040f * dir);
    move(w, "L_indexTip_wdg", base + 0.053f * dir);
    const Issues issues = check_shape(s, w);
    EXPECT_EQ(summary(issues), (Summary{"straight_limb L_index2_wdg", "straight_limb R_index2_wdg"}));
    const rs::GuideIssue* left = find_issue(issues, "straight_limb", "L_index2_wdg");
    ASSERT_NE(left, nullptr);
    EXPECT_EQ(left->message, "the finger through L_index2_wdg (L_index1_wdg to L_indexTip_wdg) is straight (curl 0.0 "
                             "degrees): the build will use the template's curl direction");
}

TEST(GuideChecks, KneeOnTheHipIsAZeroLengthError) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    move(w, "L_knee_wdg", at(w, "L_hip_wdg"));
    const Issues issues = check_shape(s, w);
    EXPECT_EQ(summary(issues), (Summary{"zero_length L_knee_wdg", "zero_length R_knee_wdg"}));  // mirrored too
    EXPECT_TRUE(rs::has_guide_errors(issues));
    const rs::GuideIssue* left = find_issue(issues, "zero_length", "L_knee_wdg");
    ASSERT_NE(left, nullptr);
    EXPECT_EQ(left->severity, rs::GuideSeverity::Error);
    EXPECT_EQ(left->message, "L_knee_wdg sits on its parent L_hip_wdg: the bone between them has zero length");
    EXPECT_EQ(rs::format_guide_issue(*left),
              "error: zero_length: L_knee_wdg sits on its parent L_hip_wdg: the bone between them has zero length. "
              "Fix: drag L_knee_wdg off L_hip_wdg to the joint's centre");
    // The errors come first, ahead of any warning.
    EXPECT_EQ(issues.front().severity, rs::GuideSeverity::Error);

    // 2e-4 of the height in front of the hip is a bone, but a short one (and across the leg,
    // so the knee is not in line with the hip and the ankle).
    rs::WidgetSet near = s.defaults;
    move(near, "L_knee_wdg", at(near, "L_hip_wdg") + glm::vec3(0.0f, 0.0f, 2e-4f * s.height));
    const Issues short_only = check_shape(s, near);
    EXPECT_FALSE(rs::has_guide_errors(short_only));
    EXPECT_EQ(summary(short_only), (Summary{"short_bone L_knee_wdg", "short_bone R_knee_wdg"}));
}

// The wrist pulled 0.5 m out along the forearm (bend unchanged), mirroring off: only it is out.
TEST(GuideChecks, WidgetFarOutsideIsOutsideMesh) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    w.mirror.enabled = false;
    const glm::vec3 elbow = at(w, "L_elbow_wdg"), wrist = at(w, "L_wrist_wdg");
    move(w, "L_wrist_wdg", wrist + 0.5f * glm::normalize(wrist - elbow));
    const Issues issues = rs::check_guides(w, &s.context, s.scene.bounds, &s.defaults);
    Summary expected = summary(rs::check_guides(s.defaults, &s.context, s.scene.bounds, &s.defaults));
    expected.push_back("outside_mesh L_wrist_wdg");
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(summary(issues), expected);
    const rs::GuideIssue* out = find_issue(issues, "outside_mesh", "L_wrist_wdg");
    ASSERT_NE(out, nullptr);
    EXPECT_EQ(out->message, "L_wrist_wdg is outside the mesh");
    // Without a mesh there is no outside check at all.
    EXPECT_EQ(summary(check_shape(s, w)), Summary{});
}

// The belly joint pushed forward through the skin: 0.5% of the height out is within tolerance,
// 2% is outside.
TEST(GuideChecks, OutsideMeshHasATolerance) {
    const Sample& s = sample("biped");
    const glm::vec3 start = at(s.defaults, "C_spine2_wdg"), forward(0.0f, 0.0f, 1.0f);
    const std::vector<float> hits = rs::ray_hits(s.scene.mesh, rs::Ray{start, forward});
    ASSERT_FALSE(hits.empty());
    for (const float out : {0.005f, 0.02f}) {
        rs::WidgetSet w = s.defaults;
        move(w, "C_spine2_wdg", start + (hits[0] + out * s.height) * forward);
        const bool flagged = find_issue(rs::check_guides(w, &s.context, s.scene.bounds, &s.defaults), "outside_mesh",
                                        "C_spine2_wdg") != nullptr;
        EXPECT_EQ(flagged, out > rs::kOutsideFraction) << out;
    }
}

// The tail's tip turned back towards tail5: turning 170 degrees folds, 140 does not.
TEST(GuideChecks, TailTurningBackIsAFoldedChain) {
    const Sample& s = sample("quadruped");
    const glm::vec3 t5 = at(s.defaults, "C_tail5_wdg"), t6 = at(s.defaults, "C_tail6_wdg");
    const glm::vec3 back = glm::normalize(t5 - t6), across = glm::normalize(glm::cross(back, glm::vec3(1, 0, 0)));
    for (const float turn : {170.0f, 140.0f}) {
        rs::WidgetSet w = s.defaults;
        const float a = (180.0f - turn) / 57.29577951f;  // between the new bone and the way back
        move(w, "C_tailTip_wdg", t6 + glm::length(t5 - t6) * (std::cos(a) * back + std::sin(a) * across));
        const Issues issues = check_shape(s, w);
        if (turn > rs::kFoldedDegrees) {
            EXPECT_EQ(summary(issues), Summary{"folded_chain C_tail6_wdg"});
            EXPECT_EQ(issues.at(0).message,
                      "C_tail folds back on itself at C_tail6_wdg: C_tail5_wdg -> C_tail6_wdg -> C_tailTip_wdg turns 170 degrees");
        } else {
            EXPECT_EQ(summary(issues), Summary{});
        }
    }
}

// The head end dragged back down into the neck folds the neck chain at the head, even though
// the jaw (a side branch) still hangs below it.
TEST(GuideChecks, HeadEndIntoTheNeckIsAFoldedChain) {
    const Sample& s = sample("quadruped");
    rs::WidgetSet w = s.defaults;
    const glm::vec3 neck = at(w, "C_neck3_wdg"), head = at(w, "C_head_wdg");
    move(w, "C_headEnd_wdg", head + 0.8f * (neck - head));
    EXPECT_EQ(summary(check_shape(s, w)), Summary{"folded_chain C_head_wdg"});
}

// index2 -> index3 shrunk to 10% of its length is 6% of its neighbours' mean; 30% is 20%.
TEST(GuideChecks, ShortFingerBoneIsFlagged) {
    const Sample& s = sample("biped");
    const glm::vec3 i2 = at(s.defaults, "L_index2_wdg"), i3 = at(s.defaults, "L_index3_wdg");
    for (const float keep : {0.1f, 0.3f}) {
        rs::WidgetSet w = s.defaults;
        move(w, "L_index3_wdg", i2 + keep * (i3 - i2));
        const Issues issues = check_shape(s, w);
        if (keep < 0.2f) {
            EXPECT_EQ(summary(issues), (Summary{"short_bone L_index3_wdg", "short_bone R_index3_wdg"}));
            const rs::GuideIssue* left = find_issue(issues, "short_bone", "L_index3_wdg");
            ASSERT_NE(left, nullptr);
            EXPECT_EQ(left->message, "the bone L_index2_wdg -> L_index3_wdg is 6% as long as its neighbours in L_hand");
        } else {
            EXPECT_EQ(summary(issues), Summary{});
        }
    }
}

// Mirroring off, the right elbow pushed forward across its shoulder-wrist line: against its
// left partner the pair disagrees; against the template it is the right elbow that is wrong.
TEST(GuideChecks, RightElbowBendingForwardIsFlipped) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    w.mirror.enabled = false;
    const glm::vec3 shoulder = at(w, "R_shoulder_wdg"), wrist = at(w, "R_wrist_wdg");
    move(w, "R_elbow_wdg", off_line(shoulder, wrist, {0, 0, 1}, 0.02f * s.height));
    const Issues pair = rs::check_guides(w, nullptr, s.scene.bounds, nullptr);
    EXPECT_EQ(summary(pair), Summary{"flipped_bend L_elbow_wdg"});
    EXPECT_EQ(pair.at(0).message,
              "L_elbow_wdg and its mirror partner R_elbow_wdg bend opposite ways: the two sides would bend differently");
    const Issues vs_template = check_shape(s, w);
    EXPECT_EQ(summary(vs_template), Summary{"flipped_bend R_elbow_wdg"});
    EXPECT_EQ(vs_template.at(0).fix, "move R_elbow_wdg to the other side of the line from R_shoulder_wdg to R_wrist_wdg");
}

// In a T-pose (bounds wide enough that the arms are not lowered) the elbows' bend normals are
// vertical, opposite on the two sides, and mirror images of each other: the pair agrees until
// one elbow crosses its line.
TEST(GuideChecks, TPoseElbowsMirrorEachOther) {
    const float h = 1.8f;
    const rs::Bounds wide{glm::vec3(-0.95f, 0.0f, -0.2f), glm::vec3(0.95f, h, 0.2f)};
    rs::WidgetSet w = rs::place_template(rs::load_template(rs::template_path("biped")), wide);
    EXPECT_EQ(at(w, "L_wrist_wdg").y, at(w, "L_shoulder_wdg").y);  // still a T
    EXPECT_EQ(summary(rs::check_guides(w, nullptr, wide, nullptr)), Summary{});
    w.mirror.enabled = false;
    const glm::vec3 shoulder = at(w, "L_shoulder_wdg"), wrist = at(w, "L_wrist_wdg");
    move(w, "L_elbow_wdg", off_line(shoulder, wrist, {0, 0, 1}, 0.02f * h));
    EXPECT_EQ(summary(rs::check_guides(w, nullptr, wide, nullptr)), Summary{"flipped_bend L_elbow_wdg"});
}

// Mirroring on, the stifle reflected across its hip-hock line: the pair still mirrors, so only
// the template comparison sees that both hind legs now bend the wrong way.
TEST(GuideChecks, StifleBendingBackwardsIsFlippedAgainstTheTemplate) {
    const Sample& s = sample("quadruped");
    rs::WidgetSet w = s.defaults;
    const glm::vec3 hip = at(w, "L_hip_wdg"), hock = at(w, "L_hock_wdg"), stifle = at(w, "L_stifle_wdg");
    const glm::vec3 u = glm::normalize(hock - hip);
    const glm::vec3 foot = hip + glm::dot(stifle - hip, u) * u;  // the stifle's foot on the line
    move(w, "L_stifle_wdg", 2.0f * foot - stifle);
    EXPECT_EQ(summary(check_shape(s, w)), (Summary{"flipped_bend L_stifle_wdg", "flipped_bend R_stifle_wdg"}));
    EXPECT_EQ(summary(rs::check_guides(w, nullptr, s.scene.bounds, nullptr)), Summary{});
}

TEST(GuideChecks, PivotsAreNotJoints) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    move(w, "L_heel_wdg", at(w, "L_ankle_wdg"));      // on its parent: not a bone
    move(w, "L_bankIn_wdg", glm::vec3(5.0f, 5.0f, 5.0f));  // far outside: not checked
    EXPECT_EQ(summary(rs::check_guides(w, &s.context, s.scene.bounds, &s.defaults)),
              summary(rs::check_guides(s.defaults, &s.context, s.scene.bounds, &s.defaults)));
}

TEST(GuideChecks, MessagesAreOneLine) {
    const Sample& s = sample("biped");
    rs::WidgetSet w = s.defaults;
    move(w, "L_knee_wdg", at(w, "L_hip_wdg"));
    move(w, "L_elbow_wdg", 0.5f * (at(w, "L_shoulder_wdg") + at(w, "L_wrist_wdg")));
    const Issues issues = rs::check_guides(w, &s.context, s.scene.bounds, &s.defaults);
    ASSERT_GE(issues.size(), 4u);
    for (const rs::GuideIssue& i : issues) {
        EXPECT_EQ(rs::format_guide_issue(i).find('\n'), std::string::npos);
        EXPECT_NE(i.message.find(i.widget), std::string::npos) << i.message;
        EXPECT_FALSE(i.fix.empty());
    }
}
