// The curve view's and the dope sheet's document commands: one key moved in value and time
// (set_key) with the pose following, undo back to the same bits, the refusals (onto another
// key's frame, outside the clip, between frames, no key), a drag of many live edits as one
// undo step, and one control's keys moved on the dope sheet while the others stay.
#include "core/document/document.h"
#include "support/test_support.h"
#include "support/document_support.h"

#include <memory>

using namespace rs;

namespace {

// Linear keys on the left foot (all its channels): rest on frame 1, translate Y 0.3 on 24.
int keyed_foot(Document& d) {
    const int foot = d.rig()->find_control("L_legIk_ctrl");
    EXPECT_GE(foot, 0);
    d.set_key_interpolation(Interpolation::Linear);
    d.select_control(foot);
    d.set_frame(1.0f);
    d.key_selected();
    d.set_frame(24.0f);
    d.begin_pose_edit();
    RigPose p = d.pose();
    p.channels[foot].translate.y = 0.3f;
    d.edit_pose(p);
    d.end_pose_edit();
    d.key_selected();
    return foot;
}

const AnimCurve& foot_ty(const Document& d) { return d.clip()->controls.at("L_legIk_ctrl").channels[1]; }

}  // namespace

TEST(DocumentKeyEdit, SetKeyMovesValueAndFrameThePoseFollowsAndUndoIsBitExact) {
    auto d = test::rigged_sample();
    const int foot = keyed_foot(*d);
    d->set_frame(12.0f);
    const std::vector<Clip> clips_before = d->clips();
    const RigPose pose_before = d->pose();
    EXPECT_FLOAT_EQ(pose_before.channels[foot].translate.y, 0.3f * 11.0f / 23.0f);

    ASSERT_TRUE(d->set_key(foot, 1, 24.0f, 20.0f, 0.5f));
    ASSERT_EQ(foot_ty(*d).keys.size(), 2u);
    EXPECT_EQ(foot_ty(*d).keys[1].frame, 20.0f);
    EXPECT_EQ(foot_ty(*d).keys[1].value, 0.5f);
    EXPECT_EQ(foot_ty(*d).keys[1].interp, Interpolation::Linear);
    EXPECT_EQ(foot_ty(*d).key_at(24.0f), nullptr);
    // The other channels keep their keys on 24.
    EXPECT_NE(d->clip()->controls.at("L_legIk_ctrl").channels[0].key_at(24.0f), nullptr);
    // Frame 12 now lies on the line from (1, 0) to (20, 0.5).
    EXPECT_NEAR(d->pose().channels[foot].translate.y, 0.5f * 11.0f / 19.0f, 1e-6f);
    EXPECT_EQ(d->status().rfind("Key L_legIk_ctrl.translateY at frame 20", 0), 0u) << d->status();

    d->undo();
    EXPECT_TRUE(same_clips(d->clips(), clips_before));
    EXPECT_EQ(d->pose().channels[foot].translate.y, pose_before.channels[foot].translate.y);  // the same bits
    EXPECT_TRUE(same_pose(d->pose(), pose_before));
    d->redo();
    EXPECT_EQ(foot_ty(*d).keys[1].frame, 20.0f);
    EXPECT_NEAR(d->pose().channels[foot].translate.y, 0.5f * 11.0f / 19.0f, 1e-6f);
}

TEST(DocumentKeyEdit, SetKeyRefusesAnotherKeysFrameOutsideTheClipAndHalfFrames) {
    auto d = test::rigged_sample();
    const int foot = keyed_foot(*d);
    const std::vector<Clip> before = d->clips();
    EXPECT_FALSE(d->set_key(foot, 1, 24.0f, 1.0f, 0.2f));  // frame 1 holds the other key
    EXPECT_TRUE(d->status_is_error());
    EXPECT_NE(d->status().find("another key is on that frame"), std::string::npos) << d->status();
    EXPECT_FALSE(d->set_key(foot, 1, 24.0f, 25.0f, 0.2f));  // the clip is 1..24
    EXPECT_NE(d->status().find("outside the clip's range"), std::string::npos) << d->status();
    EXPECT_FALSE(d->set_key(foot, 1, 24.0f, 0.0f, 0.2f));
    EXPECT_FALSE(d->set_key(foot, 1, 24.0f, 10.5f, 0.2f));  // whole frames
    EXPECT_FALSE(d->set_key(foot, 1, 13.0f, 14.0f, 0.2f));  // no key on 13
    EXPECT_FALSE(d->set_key(d->rig()->find_control("C_head_ctrl"), 1, 24.0f, 20.0f, 0.2f));  // not keyed
    EXPECT_FALSE(d->set_key(foot, 6, 24.0f, 20.0f, 0.2f));  // no channel 6
    EXPECT_TRUE(same_clips(d->clips(), before));
    // No undo step was made: undo takes away the frame-24 key itself.
    d->undo();
    EXPECT_EQ(foot_ty(*d).keys.size(), 1u);
}

TEST(DocumentKeyEdit, ADragOfLiveEditsIsOneUndoStep) {
    auto d = test::rigged_sample();
    const int foot = keyed_foot(*d);
    d->set_frame(20.0f);
    const std::vector<Clip> before = d->clips();
    const float ty_before = d->pose().channels[foot].translate.y;
    d->begin_key_drag();
    ASSERT_TRUE(d->set_key(foot, 1, 24.0f, 23.0f, 0.35f));
    EXPECT_NEAR(d->pose().channels[foot].translate.y, 0.35f * 19.0f / 22.0f, 1e-6f);  // live
    ASSERT_TRUE(d->set_key(foot, 1, 23.0f, 21.0f, 0.4f));
    ASSERT_TRUE(d->set_key(foot, 1, 21.0f, 20.0f, 0.45f));
    EXPECT_EQ(d->pose().channels[foot].translate.y, 0.45f);  // frame 20 is on the key
    d->end_key_drag();
    EXPECT_EQ(d->status().rfind("Key L_legIk_ctrl.translateY at frame 20: 0.45", 0), 0u) << d->status();
    EXPECT_TRUE(d->dirty());
    d->undo();  // the whole drag
    EXPECT_TRUE(same_clips(d->clips(), before));
    EXPECT_EQ(d->pose().channels[foot].translate.y, ty_before);
    d->undo();  // then the frame-24 key
    EXPECT_EQ(foot_ty(*d).keys.size(), 1u);
    // A drag that changed nothing leaves no step.
    d->redo();
    d->begin_key_drag();
    d->end_key_drag();
    d->undo();
    EXPECT_EQ(foot_ty(*d).keys.size(), 1u);
}

TEST(DocumentKeyEdit, DopeSheetMovesOneControlsKeysOnly) {
    auto d = test::rigged_sample();
    const int lf = d->rig()->find_control("L_legIk_ctrl"), rf = d->rig()->find_control("R_legIk_ctrl");
    d->select_control(lf);
    d->select_control(rf, SelectMode::Add);
    d->set_frame(24.0f);
    d->key_selected();
    const int per_control = 6 + int(d->rig()->controls[lf].attributes.size());
    EXPECT_EQ(d->move_control_keys("L_legIk_ctrl", 24.0f, 12.0f), per_control);
    EXPECT_EQ(keyed_frames(*d->clip(), {"L_legIk_ctrl"}), (std::vector<float>{12.0f}));
    EXPECT_EQ(keyed_frames(*d->clip(), {"R_legIk_ctrl"}), (std::vector<float>{24.0f}));
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{12.0f, 24.0f}));
    EXPECT_EQ(d->move_control_keys("L_legIk_ctrl", 5.0f, 6.0f), 0);  // no key there: no step
    d->undo();
    EXPECT_EQ(keyed_frames(*d->clip(), {"L_legIk_ctrl"}), (std::vector<float>{24.0f}));
    EXPECT_EQ(keyed_frames(*d->clip(), {"R_legIk_ctrl"}), (std::vector<float>{24.0f}));
}
