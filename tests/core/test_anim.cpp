// Animation in core: interpolation numbers (linear halfway is the mean, smooth stays flat
// between equal keys and never overshoots, stepped holds), rotations the short way, clips
// sampled into the rig's pose (switches stepped), key editing (delete, move, copy, paste
// mirrored) and the clip's JSON form, on the bundled biped.
#include "core/anim/key_ops.h"
#include "core/anim/sample_clip.h"
#include "core/base/input_error.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/mirror_pose.h"
#include "support/test_support.h"

#include <cmath>

using namespace rs;

namespace {

Rig biped_rig() { return build_scene_rig(open_scene(bundled_sample("biped"))).result.rig; }

AnimCurve curve_of(std::initializer_list<AnimKey> keys) {
    AnimCurve c;
    for (const AnimKey& k : keys) c.set_key(k.frame, k.value, k.interp);
    return c;
}

}  // namespace

TEST(AnimCurve, LinearHalfwayGivesTheMean) {
    const AnimCurve c = curve_of({{1, 2, Interpolation::Linear}, {11, 8, Interpolation::Linear}});
    EXPECT_FLOAT_EQ(sample_curve(c, 6.0f), 5.0f);
    EXPECT_FLOAT_EQ(sample_curve(c, 3.5f), 3.5f);
    EXPECT_FLOAT_EQ(sample_curve(c, -4.0f), 2.0f);  // before the first key: its value
    EXPECT_FLOAT_EQ(sample_curve(c, 40.0f), 8.0f);  // after the last
}

TEST(AnimCurve, SteppedHoldsUntilTheNextKey) {
    const AnimCurve c = curve_of({{1, 2, Interpolation::Stepped}, {11, 8, Interpolation::Linear}});
    EXPECT_FLOAT_EQ(sample_curve(c, 1.0f), 2.0f);
    EXPECT_FLOAT_EQ(sample_curve(c, 10.99f), 2.0f);
    EXPECT_FLOAT_EQ(sample_curve(c, 11.0f), 8.0f);
}

TEST(AnimCurve, SmoothBetweenEqualKeysStaysFlat) {
    const AnimCurve c = curve_of({{1, 0, Interpolation::Smooth},
                                  {10, 5, Interpolation::Smooth},
                                  {20, 5, Interpolation::Smooth},
                                  {30, 0, Interpolation::Smooth}});
    for (float f = 10.0f; f <= 20.0f; f += 0.25f) EXPECT_FLOAT_EQ(sample_curve(c, f), 5.0f) << f;
    // Rising into the plateau without passing it: monotone within [0, 5].
    float last = 0.0f;
    for (float f = 1.0f; f <= 10.0f; f += 0.25f) {
        const float v = sample_curve(c, f);
        EXPECT_GE(v, last - 1e-6f) << f;
        EXPECT_LE(v, 5.0f + 1e-6f) << f;
        last = v;
    }
    // Eases: halfway up the first segment is the mean (a symmetric ease), a quarter is below the line.
    EXPECT_NEAR(sample_curve(c, 5.5f), 2.5f, 1e-5f);
    EXPECT_LT(sample_curve(c, 3.25f), 1.25f);
}

TEST(AnimCurve, SmoothNeverOvershootsItsKeys) {
    // Uneven spacing and values, where a Catmull-Rom curve overshoots (a sharp rise then a slow one).
    const AnimCurve c = curve_of({{0, 0, Interpolation::Smooth},
                                  {2, 10, Interpolation::Smooth},
                                  {30, 11, Interpolation::Smooth},
                                  {31, -4, Interpolation::Smooth},
                                  {50, -3, Interpolation::Smooth}});
    for (size_t i = 0; i + 1 < c.keys.size(); ++i) {
        const AnimKey &a = c.keys[i], &b = c.keys[i + 1];
        for (int s = 0; s <= 100; ++s) {
            const float v = sample_curve(c, a.frame + (b.frame - a.frame) * float(s) / 100.0f);
            EXPECT_GE(v, std::min(a.value, b.value) - 1e-5f) << "segment " << i << " step " << s;
            EXPECT_LE(v, std::max(a.value, b.value) + 1e-5f) << "segment " << i << " step " << s;
        }
    }
    // At key 1 the Catmull-Rom slope 11/30 is clamped to 3 times the slow side's secant, 1/28.
    EXPECT_NEAR(auto_tangent(c, 1), 3.0f / 28.0f, 1e-6f);
    // Where it is within 3 times both secants (1 and 2) it stays: (30 - 0) / 20.
    const AnimCurve even = curve_of({{0, 0, Interpolation::Smooth}, {10, 10, Interpolation::Smooth}, {20, 30, Interpolation::Smooth}});
    EXPECT_NEAR(auto_tangent(even, 1), 1.5f, 1e-6f);
    EXPECT_FLOAT_EQ(auto_tangent(c, 3), 0.0f);  // a dip: flat
}

TEST(AnimCurve, KeysStaySortedAndReplaceOnTheSameFrame) {
    AnimCurve c = curve_of({{10, 1, Interpolation::Linear}, {1, 0, Interpolation::Linear}, {5, 3, Interpolation::Linear}});
    c.set_key(5.0f, 4.0f, Interpolation::Stepped);
    ASSERT_EQ(c.keys.size(), 3u);
    EXPECT_EQ(c.keys[0].frame, 1.0f);
    EXPECT_EQ(c.keys[1].frame, 5.0f);
    EXPECT_EQ(c.keys[1].value, 4.0f);
    EXPECT_EQ(c.keys[2].frame, 10.0f);
    EXPECT_TRUE(c.remove_key(5.0f));
    EXPECT_FALSE(c.remove_key(5.0f));
    EXPECT_FLOAT_EQ(sample_curve(c, 5.5f), 0.5f);
}

TEST(AnimKeys, RotationFromMinus170To170GoesTheShortWay) {
    const Rig rig = biped_rig();
    const int c = rig.find_control("L_shoulderFk_ctrl");
    ASSERT_GE(c, 0);
    Clip clip;
    RigPose pose = rest_pose(rig);
    pose.channels[c].rotate = {0.0f, 0.0f, -170.0f};
    set_keys(rig, clip, pose, 1.0f, {c}, Interpolation::Linear);
    pose.channels[c].rotate = {0.0f, 0.0f, 170.0f};
    set_keys(rig, clip, pose, 11.0f, {c}, Interpolation::Linear);
    const RotateOrder order = rig.controls[c].order;
    const glm::quat z180 = euler_to_quat({0.0f, 0.0f, 180.0f}, order);
    const glm::quat z170 = euler_to_quat({0.0f, 0.0f, 170.0f}, order);
    for (int f = 1; f <= 11; ++f) {
        const RigPose at = sample_clip(rig, clip, float(f), rest_pose(rig));
        const glm::quat q = euler_to_quat(at.channels[c].rotate, order);
        // Within 10 degrees of the half turn all the way (the long way passes through 0).
        const float from_half_turn = glm::degrees(2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(q, z180)))));
        EXPECT_LE(from_half_turn, 10.0f + 1e-3f) << "frame " << f;
    }
    const RigPose mid = sample_clip(rig, clip, 6.0f, rest_pose(rig));
    EXPECT_NEAR(std::abs(glm::dot(euler_to_quat(mid.channels[c].rotate, order), z180)), 1.0f, 1e-6f);
    // The last key is the same rotation as the pose's 170 degrees.
    const RigPose end = sample_clip(rig, clip, 11.0f, rest_pose(rig));
    EXPECT_NEAR(std::abs(glm::dot(euler_to_quat(end.channels[c].rotate, order), z170)), 1.0f, 1e-6f);
}

TEST(AnimKeys, TogglesAndChoicesAreSteppedAndAttributesClamped) {
    const Rig rig = biped_rig();
    const int leg = rig.find_control("L_legSettings_ctrl");
    ASSERT_GE(leg, 0);
    const int stretch = rig.find_attribute(leg, "stretch"), ikfk = rig.find_attribute(leg, "ikFk");
    ASSERT_GE(stretch, 0);
    ASSERT_GE(ikfk, 0);
    Clip clip;
    RigPose pose = rest_pose(rig);
    pose.attributes[stretch] = 0.0f;
    pose.attributes[ikfk] = 100.0f;
    set_keys(rig, clip, pose, 1.0f, {leg}, Interpolation::Smooth);
    pose.attributes[stretch] = 1.0f;
    pose.attributes[ikfk] = 0.0f;
    set_keys(rig, clip, pose, 11.0f, {leg}, Interpolation::Smooth);
    const AnimCurve& sc = clip.controls.at("L_legSettings_ctrl").attributes.at("stretch");
    ASSERT_EQ(sc.keys.size(), 2u);
    EXPECT_EQ(sc.keys[0].interp, Interpolation::Stepped);
    EXPECT_EQ(clip.controls.at("L_legSettings_ctrl").attributes.at("ikFk").keys[0].interp, Interpolation::Smooth);
    const RigPose near_end = sample_clip(rig, clip, 10.9f, rest_pose(rig));
    EXPECT_EQ(near_end.attributes[stretch], 0.0f);
    EXPECT_GT(near_end.attributes[ikfk], 0.0f);
    EXPECT_EQ(sample_clip(rig, clip, 11.0f, rest_pose(rig)).attributes[stretch], 1.0f);
    EXPECT_NEAR(sample_clip(rig, clip, 6.0f, rest_pose(rig)).attributes[ikfk], 50.0f, 1e-4f);
    // A curve past the range (edited by hand) is clamped into it.
    clip.controls["L_legSettings_ctrl"].attributes["ikFk"].set_key(21.0f, 250.0f, Interpolation::Linear);
    EXPECT_EQ(sample_clip(rig, clip, 21.0f, rest_pose(rig)).attributes[ikfk], 100.0f);
}

TEST(AnimKeys, SampledClipMovesTheFootHalfwayAndLeavesUnkeyedControlsOnTheBase) {
    const Rig rig = biped_rig();
    const int foot = rig.find_control("L_legIk_ctrl"), head = rig.find_control("C_head_ctrl");
    ASSERT_GE(foot, 0);
    ASSERT_GE(head, 0);
    Clip clip;
    RigPose pose = rest_pose(rig);
    set_keys(rig, clip, pose, 1.0f, {foot}, Interpolation::Linear);
    pose.channels[foot].translate = {0.0f, 0.2f, 0.1f};
    set_keys(rig, clip, pose, 24.0f, {foot}, Interpolation::Linear);
    RigPose base = rest_pose(rig);
    base.channels[head].rotate = {0.0f, 30.0f, 0.0f};
    const RigPose mid = sample_clip(rig, clip, 12.5f, base);
    EXPECT_NEAR(mid.channels[foot].translate.y, 0.1f, 1e-6f);
    EXPECT_NEAR(mid.channels[foot].translate.z, 0.05f, 1e-6f);
    EXPECT_EQ(mid.channels[head].rotate.y, 30.0f);
    // Evaluated: the ankle joint rises by half the key's rise at the midpoint (IK leg, no stretch).
    RigState s0, s1, sm;
    s0.resize(rig), s1.resize(rig), sm.resize(rig);
    evaluate(rig, sample_clip(rig, clip, 1.0f, base), s0);
    evaluate(rig, sample_clip(rig, clip, 24.0f, base), s1);
    evaluate(rig, mid, sm);
    const int ankle = rig.skeleton.find("L_ankle_jnt");
    ASSERT_GE(ankle, 0);
    const float y0 = joint_world(rig, s0, ankle)[3].y, y1 = joint_world(rig, s1, ankle)[3].y;
    EXPECT_NEAR(y1 - y0, 0.2f, 1e-4f);
    EXPECT_NEAR(joint_world(rig, sm, ankle)[3].y - y0, 0.1f, 1e-4f);
    // Names the rig lacks are reported by bind_clip, not fatal.
    clip.controls["X_gone_ctrl"].channels[0].set_key(1.0f, 1.0f, Interpolation::Linear);
    const BoundClip bound = bind_clip(rig, clip);
    ASSERT_EQ(bound.unknown.size(), 1u);
    EXPECT_EQ(bound.unknown[0], "X_gone_ctrl");
}

TEST(AnimKeys, DeleteMoveCopyAndPasteMirrored) {
    const Rig rig = biped_rig();
    const int lf = rig.find_control("L_legIk_ctrl"), rf = rig.find_control("R_legIk_ctrl");
    const int la = rig.find_control("L_shoulderFk_ctrl"), ra = rig.find_control("R_shoulderFk_ctrl");
    ASSERT_GE(lf, 0);
    ASSERT_GE(rf, 0);
    ASSERT_GE(la, 0);
    ASSERT_GE(ra, 0);
    Clip clip;
    RigPose pose = rest_pose(rig);
    pose.channels[lf].translate = {0.1f, 0.2f, 0.05f};
    pose.channels[lf].rotate = {10.0f, 20.0f, 30.0f};
    pose.channels[la].rotate = {5.0f, -15.0f, 40.0f};
    set_keys(rig, clip, pose, 5.0f, {lf, la}, Interpolation::Linear);
    set_keys_on_all(rig, clip, rest_pose(rig), 1.0f, Interpolation::Smooth);
    EXPECT_EQ(keyed_frames(clip), (std::vector<float>{1.0f, 5.0f}));
    EXPECT_EQ(keyed_frames(clip, {"R_legIk_ctrl"}), (std::vector<float>{1.0f}));

    const CopiedKeys copied = copy_keys(clip, 5.0f, {"L_legIk_ctrl", "L_shoulderFk_ctrl"});
    ASSERT_EQ(copied.controls.size(), 2u);
    paste_keys(rig, clip, copied, 10.0f, true);
    const RigPose at10 = sample_clip(rig, clip, 10.0f, rest_pose(rig));
    // IK controls mirror by orientation: translate X, rotate Y and Z negated; FK keeps the numbers.
    const glm::vec3 t = at10.channels[rf].translate, r = at10.channels[rf].rotate;
    EXPECT_NEAR(t.x, -0.1f, 1e-5f);
    EXPECT_NEAR(t.y, 0.2f, 1e-5f);
    EXPECT_NEAR(t.z, 0.05f, 1e-5f);
    EXPECT_NEAR(r.x, 10.0f, 1e-3f);
    EXPECT_NEAR(r.y, -20.0f, 1e-3f);
    EXPECT_NEAR(r.z, -30.0f, 1e-3f);
    const RigPose mirrored = mirror_pose(rig, pose);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(at10.channels[ra].rotate[k], mirrored.channels[ra].rotate[k], 1e-3f);
    // The left side was not keyed on 10: it holds its frame-5 key there.
    EXPECT_NEAR(at10.channels[lf].translate.x, 0.1f, 1e-6f);

    paste_keys(rig, clip, copied, 20.0f, false);
    EXPECT_NEAR(sample_clip(rig, clip, 20.0f, rest_pose(rig)).channels[lf].translate.y, 0.2f, 1e-6f);

    // A control's keys on a frame: one per channel it has, one per attribute.
    auto key_count = [&rig](int c) {
        const RigControl& rc = rig.controls[c];
        return (rc.translate ? 3 : 0) + (rc.rotate ? 3 : 0) + int(rc.attributes.size());
    };
    EXPECT_EQ(move_keys(clip, 5.0f, 8.0f, {"L_legIk_ctrl"}), key_count(lf));
    EXPECT_EQ(clip.controls.at("L_legIk_ctrl").channels[1].key_at(5.0f), nullptr);
    ASSERT_NE(clip.controls.at("L_legIk_ctrl").channels[1].key_at(8.0f), nullptr);
    EXPECT_FLOAT_EQ(clip.controls.at("L_legIk_ctrl").channels[1].key_at(8.0f)->value, 0.2f);
    // Delete every key on frame 1 (every control), then the arm's on frame 5.
    const int on_one = delete_keys(clip, 1.0f);
    EXPECT_GT(on_one, 100);
    EXPECT_EQ(keyed_frames(clip), (std::vector<float>{5.0f, 8.0f, 10.0f, 20.0f}));
    EXPECT_EQ(delete_keys(clip, 5.0f, {"L_shoulderFk_ctrl"}), key_count(la));
    EXPECT_EQ(keyed_frames(clip), (std::vector<float>{8.0f, 10.0f, 20.0f}));
}

TEST(AnimClip, JsonRoundTripAndBadInput) {
    const Rig rig = biped_rig();
    Clip clip;
    clip.name = "walk";
    clip.fps = 30;
    clip.start = 0;
    clip.end = 29;
    RigPose pose = rest_pose(rig);
    pose.channels[rig.find_control("L_legIk_ctrl")].translate = {0.1f, 0.2f, 0.05f};
    set_keys_on_all(rig, clip, pose, 0.0f, Interpolation::Smooth);
    set_keys(rig, clip, rest_pose(rig), 15.0f, {rig.find_control("L_legIk_ctrl")}, Interpolation::Stepped);
    const std::string text = clip_json(clip).dump();
    const Clip back = clip_from_json(parse_json(text, "p.rig.json"), "p.rig.json", "clip 'walk'");
    EXPECT_EQ(clip_json(back).dump(), text);
    EXPECT_EQ(back.name, "walk");
    EXPECT_EQ(back.fps, 30);
    EXPECT_EQ(back.frame_count(), 30);
    EXPECT_EQ(back.controls.at("L_legIk_ctrl").channels[1].keys[1].interp, Interpolation::Stepped);
    EXPECT_FLOAT_EQ(back.controls.at("L_legIk_ctrl").channels[1].keys[0].value, 0.2f);

    auto error_of = [](const std::string& bad) {
        try {
            clip_from_json(parse_json(bad, "p.rig.json"), "p.rig.json", "clip 0");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error_of(R"({"name":"a","fps":25,"range":[1,2],"controls":{}})"), "p.rig.json: clip 0: \"fps\" must be 24, 30 or 60");
    EXPECT_EQ(error_of(R"({"name":"a","fps":24,"range":[5,2],"controls":{}})"), "p.rig.json: clip 0: \"range\" ends before it starts");
    EXPECT_EQ(error_of(R"({"name":"a","fps":24,"range":[1,2],"controls":{"c":{"spin":[]}}})"),
              "p.rig.json: clip 0: control 'c': unknown channel 'spin'");
    EXPECT_EQ(error_of(R"({"name":"a","fps":24,"range":[1,2],"controls":{"c":{"rotateX":[[2,0,"smooth"],[1,0,"smooth"]]}}})"),
              "p.rig.json: clip 0: control 'c': rotateX: key 1: keys must be in increasing frames");
    EXPECT_EQ(error_of(R"({"name":"a","fps":24,"range":[1,2],"controls":{"c":{"rotateX":[[1,0,"bezier"]]}}})"),
              "p.rig.json: clip 0: control 'c': rotateX: key 0: interpolation must be \"stepped\", \"linear\" or \"smooth\"");
}
