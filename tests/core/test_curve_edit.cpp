// The curve view's core (core/anim/curve_edit.h): a key moved in value and time with its
// refusals, the per-pixel samples equal to playback's sample_curve for each interpolation, and
// the value range that frames a curve (a smooth curve's range is its keys': no overshoot).
#include "core/anim/curve_edit.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rs;

namespace {

AnimCurve three_keys(Interpolation interp) {
    AnimCurve c;
    c.set_key(1.0f, 0.0f, interp);
    c.set_key(10.0f, 2.0f, interp);
    c.set_key(20.0f, 1.0f, interp);
    return c;
}

}  // namespace

TEST(CurveEdit, MoveKeyChangesValueAndFrameAndKeepsItsInterpolation) {
    AnimCurve c = three_keys(Interpolation::Linear);
    c.keys[1].interp = Interpolation::Stepped;
    ASSERT_TRUE(move_curve_key(c, 10.0f, 12.0f, 3.5f, 1.0f, 24.0f));
    ASSERT_EQ(c.keys.size(), 3u);
    EXPECT_EQ(c.keys[1].frame, 12.0f);
    EXPECT_EQ(c.keys[1].value, 3.5f);
    EXPECT_EQ(c.keys[1].interp, Interpolation::Stepped);
    EXPECT_EQ(c.key_at(10.0f), nullptr);
    // The value alone, on the same frame.
    ASSERT_TRUE(move_curve_key(c, 12.0f, 12.0f, -1.25f, 1.0f, 24.0f));
    EXPECT_EQ(c.keys[1].value, -1.25f);
}

TEST(CurveEdit, MoveKeyRefusesAnotherKeysFrameOutsideTheRangeAndNoKey) {
    const AnimCurve original = three_keys(Interpolation::Smooth);
    AnimCurve c = original;
    std::string why;
    EXPECT_FALSE(move_curve_key(c, 10.0f, 20.0f, 1.0f, 1.0f, 24.0f, &why));
    EXPECT_EQ(why, "another key is on that frame");
    EXPECT_FALSE(move_curve_key(c, 10.0f, 25.0f, 1.0f, 1.0f, 24.0f, &why));
    EXPECT_EQ(why, "the frame is outside the clip's range");
    EXPECT_FALSE(move_curve_key(c, 10.0f, 0.0f, 1.0f, 1.0f, 24.0f, &why));
    EXPECT_FALSE(move_curve_key(c, 11.0f, 12.0f, 1.0f, 1.0f, 24.0f, &why));
    EXPECT_EQ(why, "no key on that frame");
    EXPECT_FALSE(move_curve_key(c, 10.0f, 12.0f, std::nanf(""), 1.0f, 24.0f, &why));
    ASSERT_EQ(c.keys.size(), original.keys.size());
    for (size_t i = 0; i < c.keys.size(); ++i) {
        EXPECT_EQ(c.keys[i].frame, original.keys[i].frame);
        EXPECT_EQ(c.keys[i].value, original.keys[i].value);
    }
}

TEST(CurveEdit, SpanSamplesArePlaybacksValuesForEachInterpolation) {
    for (Interpolation interp : {Interpolation::Stepped, Interpolation::Linear, Interpolation::Smooth}) {
        const AnimCurve c = three_keys(interp);
        const std::vector<float> s = sample_curve_span(c, -2.0f, 24.0f, 105);
        ASSERT_EQ(s.size(), 105u);
        for (int i = 0; i < 105; ++i) EXPECT_EQ(s[i], sample_curve(c, -2.0f + 26.0f * (float(i) / 104.0f))) << i;
    }
    // Stepped holds 0 until frame 10, linear is at 1 on frame 5.5.
    const std::vector<float> stepped = sample_curve_span(three_keys(Interpolation::Stepped), 1.0f, 10.0f, 10);
    EXPECT_EQ(stepped[8], 0.0f);
    EXPECT_EQ(stepped[9], 2.0f);
    EXPECT_FLOAT_EQ(sample_curve_span(three_keys(Interpolation::Linear), 1.0f, 10.0f, 3)[1], 1.0f);
}

TEST(CurveEdit, ValueRangeFramesTheKeysAndTheCurve) {
    const ValueRange smooth = curve_value_range(three_keys(Interpolation::Smooth), 1.0f, 20.0f, 400);
    EXPECT_EQ(smooth.lo, 0.0f);
    EXPECT_EQ(smooth.hi, 2.0f);  // clamped tangents: the peak key is the top
    const ValueRange part = curve_value_range(three_keys(Interpolation::Linear), 10.0f, 20.0f, 50);
    EXPECT_EQ(part.lo, 1.0f);
    EXPECT_EQ(part.hi, 2.0f);
    const ValueRange none = curve_value_range(AnimCurve{}, 1.0f, 24.0f, 10, 0.5f);
    EXPECT_EQ(none.lo, 0.5f);
    EXPECT_EQ(none.hi, 0.5f);
}
