// The onion skin's ghosts (issue #15): the frames shown around the current one, the skinning
// matrices of each equal to the document's own at that frame, and the cache: playback one
// frame on evaluates only the frames not shown as ghosts before, while a key edit or a pose edit makes every
// ghost again.
#include "core/document/onion_skin.h"
#include "support/test_support.h"
#include "support/document_support.h"

#include <memory>

using namespace rs;

namespace {

std::unique_ptr<Document> keyed_foot() {
    auto d = test::rigged_sample("biped");  // the matrices need no weights
    const int foot = d->rig()->find_control("L_legIk_ctrl");
    d->set_key_interpolation(Interpolation::Linear);
    d->select_control(foot);
    d->set_frame(1.0f);
    d->key_selected();
    d->set_frame(21.0f);
    RigPose p = d->pose();
    p.channels[foot].translate = glm::vec3(0.0f, 0.2f, 0.3f) * d->rig()->height;
    d->set_pose(p, "lift");
    d->key_selected();
    return d;
}

float max_difference(const std::vector<glm::mat4>& a, const std::vector<glm::mat4>& b) {
    float m = a.size() == b.size() ? 0.0f : 1e9f;
    for (size_t j = 0; j < a.size() && j < b.size(); ++j)
        for (int c = 0; c < 4; ++c) m = std::max(m, glm::length(a[j][c] - b[j][c]));
    return m;
}

}  // namespace

TEST(OnionSkin, FramesAroundTheCurrentOneInsideTheClip) {
    OnionSettings s;
    s.before = 2, s.after = 3, s.step = 2;
    const std::vector<OnionGhost> g = onion_frames(5.4f, 1, 10, s);
    // Farthest first on each side; 11 is past the clip's end.
    ASSERT_EQ(g.size(), 4u);
    EXPECT_EQ(g[0].frame, 1);
    EXPECT_EQ(g[0].offset, -2);
    EXPECT_EQ(g[1].frame, 3);
    EXPECT_EQ(g[1].offset, -1);
    EXPECT_EQ(g[2].frame, 9);
    EXPECT_EQ(g[2].offset, 2);
    EXPECT_EQ(g[3].frame, 7);
    EXPECT_EQ(g[3].offset, 1);
    s.step = 0;  // a bad step is one frame
    EXPECT_EQ(onion_frames(5.0f, 1, 10, s).size(), 5u);
}

TEST(OnionSkin, GhostsAreTheFramesOwnPoseAndAreCachedUntilTheKeysChange) {
    auto d = keyed_foot();
    d->set_frame(11.0f);
    OnionSkin onion;
    OnionSettings s;
    s.on = true;  // 2 before, 2 after, every frame
    const std::vector<OnionGhost> ghosts = onion.ghosts(*d, s);
    ASSERT_EQ(ghosts.size(), 4u);
    EXPECT_EQ(onion.evaluated(), 4);
    // Each ghost is the pose the document shows at that frame.
    std::vector<std::vector<glm::mat4>> at;
    for (const OnionGhost& g : ghosts) at.push_back(*g.skin_matrices);
    for (size_t i = 0; i < ghosts.size(); ++i) {
        d->set_frame(float(ghosts[i].frame));
        EXPECT_LT(max_difference(at[i], d->skin_matrices()), 1e-6f) << "frame " << ghosts[i].frame;
    }
    // The foot moves between the ghosts: the first (frame 9) and the last (13) differ.
    EXPECT_GT(max_difference(at[0], at[2]), 0.01f);

    // Playback one frame on: ghosts 10, 11, 13, 14 around 12; 10 and 13 were ghosts already, 11
    // (the frame left) and 14 are new.
    d->set_frame(12.0f);
    ASSERT_EQ(onion.ghosts(*d, s).size(), 4u);
    EXPECT_EQ(onion.evaluated(), 6);
    d->set_frame(12.4f);  // the same frames (rounded): nothing evaluated
    onion.ghosts(*d, s);
    EXPECT_EQ(onion.evaluated(), 6);

    // A key edit: every ghost again.
    d->set_frame(21.0f);
    RigPose p = d->pose();
    p.channels[d->active_control()].translate.y += 0.1f * d->rig()->height;
    d->set_pose(p, "higher");
    d->key_selected();
    d->set_frame(12.0f);
    onion.ghosts(*d, s);
    EXPECT_EQ(onion.evaluated(), 10);
    // Off, or at the clip's first frame with nothing before: no or fewer ghosts.
    s.on = false;
    EXPECT_TRUE(onion.ghosts(*d, s).empty());
    s.on = true;
    d->set_frame(1.0f);
    EXPECT_EQ(onion.ghosts(*d, s).size(), 2u);
}
