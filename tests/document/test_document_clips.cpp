// The clip commands behind the timeline's clip menu (ui/clip_panel.h): rename (refusing an
// empty, reserved or taken name with the reason), duplicate (the keys copied, a free name),
// delete, and the range and fps, each one undo step that undo and redo replay.
#include "core/document/document.h"
#include "core/document/document_export.h"
#include "support/test_support.h"
#include "support/document_support.h"

#include <memory>

using namespace rs;

namespace {

std::unique_ptr<Document> rigged_with_walk() {
    auto d = test::rigged_sample("biped");
    EXPECT_TRUE(d->add_clip("walk", 30, 1, 30));
    const int foot = d->rig()->find_control("L_legIk_ctrl");
    d->select_control(foot);
    d->set_frame(1.0f);
    d->key_selected();
    d->set_frame(30.0f);
    RigPose p = d->pose();
    p.channels[foot].translate.y = 0.1f;
    d->set_pose(p, "lift");
    d->key_selected();
    return d;
}

std::vector<std::string> names(const Document& d) {
    std::vector<std::string> out;
    for (const Clip& c : d.clips()) out.push_back(c.name);
    return out;
}

}  // namespace

TEST(DocumentClips, RenameRefusesEmptyReservedAndTakenNames) {
    auto d = rigged_with_walk();
    ASSERT_TRUE(d->add_clip("idle"));
    EXPECT_FALSE(d->rename_clip(1, ""));
    EXPECT_TRUE(d->status_is_error());
    EXPECT_EQ(d->status(), "Rename clip: a clip needs a name");
    EXPECT_FALSE(d->rename_clip(1, "  "));
    EXPECT_FALSE(d->rename_clip(1, "walk"));
    EXPECT_EQ(d->status(), "Rename clip: there is already a clip named 'walk'");
    EXPECT_FALSE(d->rename_clip(1, "all"));
    EXPECT_FALSE(d->rename_clip(1, "a,b"));
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "idle"}));
    EXPECT_EQ(d->clip_name_problem("idle", 1), "");  // its own name is fine
    EXPECT_NE(d->clip_name_problem("idle"), "");     // not for a new clip
    EXPECT_FALSE(d->add_clip("all"));                // nor for the commands' --clips all
    EXPECT_FALSE(d->add_clip("run,jump"));
    EXPECT_FALSE(d->add_clip("idle"));
    EXPECT_EQ(d->clips().size(), 2u);

    ASSERT_TRUE(d->rename_clip(1, "breathe"));
    EXPECT_EQ(d->status(), "Renamed the clip 'idle' to 'breathe'");
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "breathe"}));
    d->undo();
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "idle"}));
    d->redo();
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "breathe"}));
}

TEST(DocumentClips, DuplicateCopiesTheKeysUnderAFreeNameAndDeleteUndoes) {
    auto d = rigged_with_walk();
    ASSERT_TRUE(d->duplicate_clip(0));
    ASSERT_TRUE(d->duplicate_clip(0));
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "walk copy 2", "walk copy"}));
    EXPECT_EQ(d->current_clip(), 1);
    const Clip& copy = d->clips()[1];
    EXPECT_EQ(copy.fps, 30);
    EXPECT_EQ(copy.end, 30);
    EXPECT_EQ(clip_json(copy).at("controls").dump(), clip_json(d->clips()[0]).at("controls").dump());
    // The copy plays as the original: the foot at frame 30 is up 0.1.
    d->set_frame(30.0f);
    EXPECT_FLOAT_EQ(d->pose().channels[d->rig()->find_control("L_legIk_ctrl")].translate.y, 0.1f);

    // Editing the copy leaves the original alone.
    d->set_frame(1.0f);
    int on_first = 0;  // the foot's curves keyed on frame 1: every channel and attribute it has
    for (const auto& [name, anim] : d->clips()[1].controls) {
        for (const AnimCurve& c : anim.channels) on_first += c.key_at(1.0f) != nullptr;
        for (const auto& [attr, c] : anim.attributes) on_first += c.key_at(1.0f) != nullptr;
    }
    EXPECT_GE(on_first, 6);
    EXPECT_EQ(d->delete_keys_here(), on_first);
    EXPECT_EQ(keyed_frames(d->clips()[1]), (std::vector<float>{30.0f}));
    EXPECT_EQ(keyed_frames(d->clips()[0]), (std::vector<float>{1.0f, 30.0f}));

    // Delete, then undo brings it back with its keys.
    ASSERT_TRUE(d->remove_clip(1));
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "walk copy"}));
    d->undo();
    EXPECT_EQ(names(*d), (std::vector<std::string>{"walk", "walk copy 2", "walk copy"}));
    EXPECT_EQ(keyed_frames(d->clips()[1]), (std::vector<float>{30.0f}));
}

// Undoing a new clip removes the last clip: the current clip must stay a real one.
TEST(DocumentClips, UndoingANewClipKeepsTheCurrentClipInRange) {
    auto d = rigged_with_walk();
    ASSERT_TRUE(d->duplicate_clip(0));
    ASSERT_EQ(d->current_clip(), 1);
    d->undo();
    EXPECT_EQ(d->clips().size(), 1u);
    EXPECT_EQ(d->current_clip(), 0);
    d->redo();
    EXPECT_EQ(d->clips().size(), 2u);
    EXPECT_EQ(d->current_clip(), 0);  // redo brings the clip back, the choice stays
    ASSERT_TRUE(d->remove_clip(0));
    ASSERT_TRUE(d->remove_clip(0));
    EXPECT_EQ(d->current_clip(), -1);
    d->undo();
    EXPECT_EQ(d->current_clip(), 0);  // a clip is back: it is current
}

TEST(DocumentClips, RangeAndFpsEditsAreUndoSteps) {
    auto d = rigged_with_walk();
    d->set_current_clip(0);
    ASSERT_TRUE(d->set_clip_range(5, 40));
    ASSERT_TRUE(d->set_clip_fps(60));
    EXPECT_FALSE(d->set_clip_fps(25));
    EXPECT_FALSE(d->set_clip_range(10, 9));
    EXPECT_EQ(d->clip()->start, 5);
    EXPECT_EQ(d->clip()->end, 40);
    EXPECT_EQ(d->clip()->fps, 60);
    d->undo();
    EXPECT_EQ(d->clip()->fps, 30);
    EXPECT_EQ(d->clip()->end, 40);
    d->undo();
    EXPECT_EQ(d->clip()->start, 1);
    EXPECT_EQ(d->clip()->end, 30);
    d->redo();
    d->redo();
    EXPECT_EQ(d->clip()->start, 5);
    EXPECT_EQ(d->clip()->fps, 60);
    EXPECT_EQ(keyed_frames(*d->clip()), (std::vector<float>{1.0f, 30.0f}));  // the keys stay where they were
}

// File > Export's tick boxes become ExportOptions::clips: the glTF and the FBX carry the ticked
// clip alone.
TEST(DocumentClips, ExportCarriesOnlyTheChosenClipInGltfAndFbx) {
    const std::string dir = test::temp_dir();
    auto d = rigged_with_walk();
    ASSERT_TRUE(d->add_clip("idle", 24, 1, 12));
    for (const char* file : {"/one.glb", "/one.fbx"}) {
        ExportChoices choices;
        choices.path = dir + file;
        choices.options.clips = {"idle"};
        const auto report = export_document(*d, choices);
        ASSERT_TRUE(report.has_value()) << d->status();
        EXPECT_EQ(report->animations, (std::vector<std::string>{"idle"})) << file;
        choices.options.clips = {"walk", "idle"};
        EXPECT_EQ(export_document(*d, choices)->animations, (std::vector<std::string>{"walk", "idle"})) << file;
    }
}
