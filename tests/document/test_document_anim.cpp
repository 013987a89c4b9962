// The document's animation commands with no display: keys on the selection, one channel and
// every control, auto-key, delete, move and paste mirrored as undo steps interleaved with the
// pose edits, going to a frame, playback, and clips that save, reopen and rebuild with their
// keys (by control name, after moving widgets).
#include "core/anim/sample_clip.h"
#include "core/document/document.h"
#include "core/document/document_export.h"
#include "core/project/project.h"
#include "support/test_support.h"
#include "support/document_support.h"

#include <memory>

using namespace rs;

namespace {

int control(const Document& d, const std::string& name) {
    const int c = d.rig()->find_control(name);
    EXPECT_GE(c, 0) << name;
    return c;
}

// The pose with one control's translation changed, as a channel-box drag leaves it.
void drag_translate(Document& d, int c, glm::vec3 t) {
    d.begin_pose_edit();
    RigPose p = d.pose();
    p.channels[c].translate = t;
    d.edit_pose(p);
    d.end_pose_edit();
}

}  // namespace

TEST(DocumentAnim, KeyMoveKeyPlaysThroughTheMidpointAndUndoRemovesTheKey) {
    auto d = test::rigged_sample();
    const int foot = control(*d, "L_legIk_ctrl");
    d->set_key_interpolation(Interpolation::Linear);
    d->select_control(foot);
    d->set_frame(1.0f);
    d->key_selected();  // frame 1: rest
    ASSERT_NE(d->clip(), nullptr);
    EXPECT_EQ(d->clip()->name, "clip");
    d->set_frame(24.0f);
    drag_translate(*d, foot, {0.0f, 0.3f, 0.0f});
    d->key_selected();
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{1.0f, 24.0f}));
    // Going to frame 12.5 puts the foot halfway (linear keys).
    d->set_frame(12.5f);
    EXPECT_NEAR(d->pose().channels[foot].translate.y, 0.15f, 1e-6f);
    // Playback from frame 1 at 24 fps: after 11.5 / 24 s it is at frame 12.5.
    d->set_frame(1.0f);
    d->set_playing(true);
    for (int i = 0; i < 23; ++i) d->advance(0.5 / 24.0);
    EXPECT_NEAR(d->current_frame(), 12.5f, 1e-4f);
    EXPECT_NEAR(d->pose().channels[foot].translate.y, 0.15f, 1e-5f);
    // Looping: 24 frames later it is on the same frame.
    d->advance(1.0);
    EXPECT_NEAR(d->current_frame(), 12.5f, 1e-3f);
    d->set_playing(false);
    // Undo takes away the frame-24 key; the drag before it is the next undo.
    d->set_frame(24.0f);
    d->undo();
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{1.0f}));
    EXPECT_NEAR(d->pose().channels[foot].translate.y, 0.3f, 1e-6f);  // the pose the key was set from
    d->undo();
    EXPECT_EQ(d->pose().channels[foot].translate.y, 0.0f);
    d->redo();
    d->redo();
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{1.0f, 24.0f}));
}

TEST(DocumentAnim, AutoKeyKeysTheChangedControlOnlyAsOneStep) {
    auto d = test::rigged_sample();
    const int foot = control(*d, "L_legIk_ctrl");
    d->set_auto_key(true);
    d->set_frame(10.0f);
    drag_translate(*d, foot, {0.05f, 0.1f, 0.0f});
    ASSERT_NE(d->clip(), nullptr);
    EXPECT_EQ(keyed_frames(*d->clip(), {"L_legIk_ctrl"}), (std::vector<float>{10.0f}));
    EXPECT_EQ(d->clip()->controls.count("C_head_ctrl"), 0u);
    EXPECT_EQ(d->clip()->controls.size(), 1u);
    d->undo();  // the drag and its key together (and the clip the key made)
    EXPECT_EQ(d->pose().channels[foot].translate, glm::vec3(0.0f));
    EXPECT_TRUE(d->clips().empty());
    EXPECT_EQ(d->clip(), nullptr);
    d->redo();
    EXPECT_EQ(d->pose().channels[foot].translate, glm::vec3(0.05f, 0.1f, 0.0f));
    EXPECT_EQ(keyed_frames(*d->clip()), (std::vector<float>{10.0f}));
}

TEST(DocumentAnim, ChannelKeysDeleteMoveAndPasteMirrored) {
    auto d = test::rigged_sample();
    const int lf = control(*d, "L_legIk_ctrl"), rf = control(*d, "R_legIk_ctrl");
    d->set_frame(5.0f);
    drag_translate(*d, lf, {0.1f, 0.2f, 0.0f});
    d->key_channel(lf, 1);  // translate Y only
    const ControlAnim& anim = d->clip()->controls.at("L_legIk_ctrl");
    EXPECT_EQ(anim.channels[1].keys.size(), 1u);
    EXPECT_TRUE(anim.channels[0].empty());
    d->select_control(lf);
    d->key_selected();
    d->copy_keys();
    d->select_control(rf);
    d->set_frame(15.0f);
    d->paste_keys(true);
    EXPECT_NEAR(d->pose().channels[rf].translate.x, -0.1f, 1e-6f);
    EXPECT_NEAR(d->pose().channels[rf].translate.y, 0.2f, 1e-6f);
    d->select_control(lf);
    d->set_frame(5.0f);
    EXPECT_EQ(d->move_keys(5.0f, 8.0f), 6 + int(d->rig()->controls[lf].attributes.size()));
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{8.0f}));
    d->set_frame(8.0f);
    EXPECT_GT(d->delete_keys_here(), 0);
    EXPECT_TRUE(d->selected_keyed_frames().empty());
    d->undo();
    EXPECT_EQ(d->selected_keyed_frames(), (std::vector<float>{8.0f}));
    // Stepping between keys of the selection (none selected: every control's).
    d->select_control(-1);
    d->set_frame(1.0f);
    d->step_key(+1);
    EXPECT_EQ(d->current_frame(), 8.0f);
    d->step_key(+1);
    EXPECT_EQ(d->current_frame(), 15.0f);
    d->step_key(-1);
    EXPECT_EQ(d->current_frame(), 8.0f);
    d->step_frame(+1);
    EXPECT_EQ(d->current_frame(), 9.0f);
}

TEST(DocumentAnim, ClipsSaveReopenAndRebuildWithTheSameKeys) {
    const std::string dir = test::temp_dir();
    auto d = test::rigged_sample();
    ASSERT_TRUE(d->add_clip("walk", 30, 0, 29));
    ASSERT_TRUE(d->add_clip("idle", 24, 1, 48));
    EXPECT_FALSE(d->add_clip("idle"));  // names are unique
    EXPECT_FALSE(d->add_clip("run", 25));
    d->set_current_clip(0);
    const int foot = control(*d, "L_legIk_ctrl"), arm = control(*d, "L_shoulderFk_ctrl");
    d->set_frame(0.0f);
    d->key_all();
    d->set_frame(15.0f);
    drag_translate(*d, foot, {0.0f, 0.25f, 0.1f});
    RigPose p = d->pose();
    p.channels[arm].rotate = {0.0f, 0.0f, -60.0f};
    d->set_pose(p, "arm");
    d->select_control(foot);
    d->select_control(arm, SelectMode::Add);
    d->key_selected();
    const std::string first = clip_json(d->clips()[0]).dump();
    ASSERT_TRUE(d->save_as(dir + "/anim.rig.json"));

    // Reopened: the same clips, bit for bit, and the pose at frame 7.5 sampled the same.
    Document back;
    ASSERT_TRUE(back.open(dir + "/anim.rig.json")) << back.status();
    ASSERT_EQ(back.clips().size(), 2u);
    EXPECT_EQ(clip_json(back.clips()[0]).dump(), first);
    EXPECT_EQ(back.clips()[1].name, "idle");
    EXPECT_EQ(back.clips()[1].frame_count(), 48);
    ASSERT_TRUE(back.build_rig());
    back.stop_weights();
    back.set_current_clip(0);
    back.set_frame(7.5f);
    d->set_frame(7.5f);
    EXPECT_EQ(back.pose().channels[foot].translate, d->pose().channels[foot].translate);
    EXPECT_EQ(back.pose().channels[arm].rotate, d->pose().channels[arm].rotate);
    EXPECT_GT(back.pose().channels[foot].translate.y, 0.0f);

    // Moving widgets and rebuilding keeps the keys by control name.
    back.edit_widgets();
    const int knee = back.widgets().find("L_knee_wdg");
    back.set_widget_position(knee, back.widgets().widgets[knee].position + glm::vec3(0.0f, 0.0f, 0.02f));
    ASSERT_TRUE(back.build_rig());
    back.stop_weights();
    EXPECT_EQ(clip_json(back.clips()[0]).dump(), first);
    back.set_frame(15.0f);
    EXPECT_NEAR(back.pose().channels[back.rig()->find_control("L_legIk_ctrl")].translate.y, 0.25f, 1e-6f);
    EXPECT_NEAR(back.pose().channels[back.rig()->find_control("L_shoulderFk_ctrl")].rotate.z, -60.0f, 1e-4f);

    // A project with a bad clip is one line naming the file.
    std::string text = test::read_file(dir + "/anim.rig.json");
    text.replace(text.find("\"fps\":30"), 8, "\"fps\":31");
    test::write_file(dir + "/bad.rig.json", text);
    Document bad;
    EXPECT_FALSE(bad.open(dir + "/bad.rig.json"));
    EXPECT_NE(bad.status().find("bad.rig.json: clip 0: \"fps\" must be 24, 30 or 60"), std::string::npos) << bad.status();
}

TEST(DocumentAnim, FileExportWithTheClipsBakesEachClip) {
    const std::string dir = test::temp_dir();
    auto d = test::rigged_sample();
    const int foot = control(*d, "L_legIk_ctrl");
    d->select_control(foot);
    d->set_frame(1.0f);
    d->key_selected();
    d->set_frame(24.0f);
    drag_translate(*d, foot, {0.0f, 0.2f, 0.0f});
    d->key_selected();
    ASSERT_TRUE(d->add_clip("idle", 30, 1, 10));
    ExportChoices choices;  // as File > Export glTF with "Animation clips" ticked
    choices.path = dir + "/anim.glb";
    choices.options.clips = {"all"};
    const auto report = export_document(*d, choices);
    ASSERT_TRUE(report.has_value()) << d->status();
    EXPECT_EQ(report->animations, (std::vector<std::string>{"clip", "idle"}));
    choices.options.clips.clear();  // unticked: no animation
    EXPECT_TRUE(export_document(*d, choices)->animations.empty());
}
