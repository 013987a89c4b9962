// Pick-walk on both bundled samples: up reaches the root, down follows the chains, down then up
// comes back, left/right cycle the fingers and cross to the mirror side (pick_walk.h's rules).
#include "core/base/names.h"
#include "core/pose/pick_walk.h"
#include "core/project/scene.h"
#include "core/project/scene_rig.h"
#include "support/test_support.h"

#include <string>
#include <vector>

using namespace rs;

namespace {

Rig sample_rig(const std::string& name) { return build_scene_rig(open_scene(bundled_sample(name))).result.rig; }

// The names visited by walking `dir` from `start`, `steps` times (stays included).
std::vector<std::string> walk(const Rig& rig, const PickWalkTable& t, const std::string& start, WalkDirection dir, int steps) {
    std::vector<std::string> out;
    int c = rig.find_control(start);
    EXPECT_GE(c, 0) << start;
    for (int i = 0; i < steps && c >= 0; ++i) {
        c = pick_walk(t, c, dir);
        out.push_back(c >= 0 ? rig.controls[c].name : "-1");
    }
    return out;
}

using Names = std::vector<std::string>;
constexpr WalkDirection kUp = WalkDirection::Up, kDown = WalkDirection::Down, kLeft = WalkDirection::Left,
                        kRight = WalkDirection::Right;

}  // namespace

TEST(PickWalk, UpFromEveryControlReachesTheRoot) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Rig rig = sample_rig(sample);
        const PickWalkTable t = make_pick_walk_table(rig);
        const int root = rig.find_control("C_root_ctrl");
        ASSERT_GE(root, 0);
        EXPECT_EQ(pick_walk(t, root, kUp), root);  // the root stays
        for (int c = 0; c < int(rig.controls.size()); ++c) {
            int at = c, steps = 0;
            while (at != root && steps++ < 20) at = pick_walk(t, at, kUp);
            EXPECT_EQ(at, root) << sample << ": " << rig.controls[c].name;
        }
    }
}

TEST(PickWalk, OutOfRangeControlsGiveMinusOne) {
    const Rig rig = sample_rig("biped");
    const PickWalkTable t = make_pick_walk_table(rig);
    EXPECT_EQ(pick_walk(t, -1, kUp), -1);
    EXPECT_EQ(pick_walk(t, int(rig.controls.size()), kDown), -1);
}

TEST(PickWalk, DownFollowsTheChains) {
    const Rig biped = sample_rig("biped");
    const PickWalkTable b = make_pick_walk_table(biped);
    EXPECT_EQ(walk(biped, b, "C_root_ctrl", kDown, 6),
              (Names{"C_body_ctrl", "C_spine1Fk_ctrl", "C_spine2Fk_ctrl", "C_spine3Fk_ctrl", "C_chestFk_ctrl", "C_chestFk_ctrl"}));
    EXPECT_EQ(walk(biped, b, "C_chest_ctrl", kDown, 3), (Names{"C_neck_ctrl", "C_head_ctrl", "C_jaw_ctrl"}));
    // A limb hangs from what carries it and walks down from its top control.
    EXPECT_EQ(walk(biped, b, "L_clavicle_ctrl", kUp, 1), (Names{"C_chest_ctrl"}));
    EXPECT_EQ(walk(biped, b, "L_clavicle_ctrl", kDown, 2), (Names{"L_shoulderFk_ctrl", "L_elbowFk_ctrl"}));
    EXPECT_EQ(walk(biped, b, "L_armIk_ctrl", kUp, 2), (Names{"L_clavicle_ctrl", "C_chest_ctrl"}));
    EXPECT_EQ(walk(biped, b, "R_legIk_ctrl", kUp, 3), (Names{"R_hipFk_ctrl", "C_hips_ctrl", "C_body_ctrl"}));
    // From the hand, the nearest finger root: the thumb's, now that the fit measures the hand.
    EXPECT_EQ(walk(biped, b, "L_shoulderFk_ctrl", kDown, 6),
              (Names{"L_elbowFk_ctrl", "L_wristFk_ctrl", "L_hand_ctrl", "L_thumb1_ctrl", "L_thumb2_ctrl", "L_thumb3_ctrl"}));
    EXPECT_EQ(walk(biped, b, "R_hipFk_ctrl", kDown, 4), (Names{"R_kneeFk_ctrl", "R_ankleFk_ctrl", "R_ballFk_ctrl", "R_ballFk_ctrl"}));
    EXPECT_EQ(walk(biped, b, "L_legIk_ctrl", kDown, 1), (Names{"L_legIk_ctrl"}));  // a leaf stays

    const Rig quad = sample_rig("quadruped");
    const PickWalkTable q = make_pick_walk_table(quad);
    EXPECT_EQ(walk(quad, q, "C_root_ctrl", kDown, 8),
              (Names{"C_body_ctrl", "C_pelvis_ctrl", "C_tail1_ctrl", "C_tail2_ctrl", "C_tail3_ctrl", "C_tail4_ctrl", "C_tail5_ctrl", "C_tail6_ctrl"}));
    EXPECT_EQ(walk(quad, q, "L_shoulderFk_ctrl", kDown, 3), (Names{"L_elbowFk_ctrl", "L_carpusFk_ctrl", "L_frontPawFk_ctrl"}));
    EXPECT_EQ(walk(quad, q, "R_hipFk_ctrl", kDown, 3), (Names{"R_stifleFk_ctrl", "R_hockFk_ctrl", "R_hindPawFk_ctrl"}));
    EXPECT_EQ(walk(quad, q, "L_ear1_ctrl", kDown, 2), (Names{"L_ear2_ctrl", "L_ear2_ctrl"}));
}

TEST(PickWalk, DownThenUpComesBack) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Rig rig = sample_rig(sample);
        const PickWalkTable t = make_pick_walk_table(rig);
        int chains = 0;
        for (int c = 0; c < int(rig.controls.size()); ++c) {
            const int down = pick_walk(t, c, kDown);
            if (down == c) continue;
            ++chains;
            EXPECT_EQ(pick_walk(t, down, kUp), c) << sample << ": " << rig.controls[c].name;
        }
        EXPECT_GT(chains, 20) << sample;
    }
    const Rig rig = sample_rig("biped");
    const PickWalkTable t = make_pick_walk_table(rig);
    EXPECT_EQ(walk(rig, t, "L_wristFk_ctrl", kUp, 2), (Names{"L_elbowFk_ctrl", "L_shoulderFk_ctrl"}));
}

TEST(PickWalk, LeftRightCrossToTheMirrorSideOrCycleSiblings) {
    const Rig biped = sample_rig("biped");
    const PickWalkTable b = make_pick_walk_table(biped);
    // A module's top controls and single-child links cross to the other side with either key.
    for (const char* name : {"L_armIk_ctrl", "L_armPole_ctrl", "L_shoulderFk_ctrl", "L_elbowFk_ctrl", "L_hand_ctrl", "L_legIk_ctrl", "L_index2_ctrl"}) {
        const std::string mirrored = "R" + std::string(name + 1);
        EXPECT_EQ(walk(biped, b, name, kRight, 2), (Names{mirrored, name}));
        EXPECT_EQ(walk(biped, b, name, kLeft, 2), (Names{mirrored, name}));
    }
    // The fingers under the hand control cycle in the template's order.
    EXPECT_EQ(walk(biped, b, "L_thumb1_ctrl", kRight, 5),
              (Names{"L_index1_ctrl", "L_middle1_ctrl", "L_ring1_ctrl", "L_pinky1_ctrl", "L_thumb1_ctrl"}));
    EXPECT_EQ(walk(biped, b, "R_index1_ctrl", kLeft, 2), (Names{"R_thumb1_ctrl", "R_pinky1_ctrl"}));
    // Centre controls cycle through the centre controls under the same parent.
    EXPECT_EQ(walk(biped, b, "C_hips_ctrl", kRight, 4), (Names{"C_chest_ctrl", "C_spine1Fk_ctrl", "C_bodyPivot_ctrl", "C_hips_ctrl"}));
    EXPECT_EQ(walk(biped, b, "C_neck_ctrl", kLeft, 1), (Names{"C_spineSettings_ctrl"}));
    EXPECT_EQ(walk(biped, b, "C_root_ctrl", kLeft, 1), (Names{"C_root_ctrl"}));
    EXPECT_EQ(walk(biped, b, "C_head_ctrl", kRight, 1), (Names{"C_head_ctrl"}));

    const Rig quad = sample_rig("quadruped");
    const PickWalkTable q = make_pick_walk_table(quad);
    EXPECT_EQ(walk(quad, q, "L_frontLegIk_ctrl", kRight, 1), (Names{"R_frontLegIk_ctrl"}));
    EXPECT_EQ(walk(quad, q, "R_hockFk_ctrl", kLeft, 1), (Names{"L_hockFk_ctrl"}));
    EXPECT_EQ(walk(quad, q, "L_ear1_ctrl", kRight, 1), (Names{"R_ear1_ctrl"}));
    EXPECT_EQ(walk(quad, q, "C_pelvis_ctrl", kRight, 4), (Names{"C_chest_ctrl", "C_spine1Fk_ctrl", "C_bodyPivot_ctrl", "C_pelvis_ctrl"}));
}

// The walk is mirror-symmetric: from the mirror control every key leads to the mirror of
// where it leads from the control. (A centre control whose only children are sided, like the
// hips above the legs, goes Down to the left one: the one case that cannot be symmetric.)
TEST(PickWalk, WalksAreMirrorSymmetric) {
    for (const char* sample : {"biped", "quadruped"}) {
        const Rig rig = sample_rig(sample);
        const PickWalkTable t = make_pick_walk_table(rig);
        for (int c = 0; c < int(rig.controls.size()); ++c) {
            const int m = rig.find_control(mirror_name(rig.controls[c].name));
            ASSERT_GE(m, 0) << rig.controls[c].name;
            for (WalkDirection d : {kUp, kDown, kLeft, kRight}) {
                if (c == m && rig.controls[pick_walk(t, c, d)].side != Side::Center) {
                    EXPECT_EQ(rig.controls[pick_walk(t, c, d)].side, Side::Left) << rig.controls[c].name;
                    continue;
                }
                EXPECT_EQ(rig.controls[pick_walk(t, m, d)].name, mirror_name(rig.controls[pick_walk(t, c, d)].name))
                    << sample << ": " << rig.controls[c].name << " direction " << int(d);
            }
        }
    }
}

TEST(PickWalk, TheRigOverloadAgreesWithTheTable) {
    const Rig rig = sample_rig("biped");
    const int c = rig.find_control("L_elbowFk_ctrl");
    EXPECT_EQ(rig.controls[pick_walk(rig, c, kDown)].name, "L_wristFk_ctrl");
    EXPECT_EQ(rig.controls[pick_walk(rig, c, kUp)].name, "L_shoulderFk_ctrl");
}
