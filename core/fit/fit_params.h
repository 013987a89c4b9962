// The fit's tunable constants, in one place so that they can be chosen on all characters at
// once and checked leave-one-out (tests/core/test_fit_score.cpp). The defaults are the values
// chosen that way on the 14 shared characters.
#pragma once

namespace rs {

struct FitParams {
    // Biped: hip joints above the crotch, as a fraction of the leg length (crotch to ground).
    float hip_above_crotch = 0.04f;
    // Biped: shoulder joints inside the armpit plane, as a fraction of the arm (armpit to tip;
    // negative: outside it).
    float shoulder_inset = 0.0f;
    // Quadruped: the spine runs this far up the body's front-to-back section, belly to back.
    float spine_height_in_body = 0.5f;
    // Quadruped: the pelvis sits this fraction of the hind-to-front leg distance in front of
    // the hind legs' tops.
    float pelvis_inset = 0.18f;
    // Quadruped: the stifle and hock heights above the ground, as fractions of the pelvis's
    // (the template's own are 0.61 and 0.26).
    float stifle_height = 0.7f;
    float hock_height = 0.4f;
    // Quadruped: the front elbow and carpus heights above the ground, as fractions of the
    // chest's (the template's own are 0.56 and 0.19).
    float elbow_height = 0.51f;
    float carpus_height = 0.14f;
    // A joint pulled back inside the skin (pull_inside.h) moves at most this many of its
    // bone's lengths (4 to 8 score the same; the grid keeps the first, the shorter move).
    float pull_reach = 4.0f;
    // ... and a left joint keeps at least this fraction of its distance from the mirror plane.
    // A guard, not a fit: not in the leave-one-out grid, because the joints' mean distance to
    // the artist's always prefers less (0.1 of five tried), towards a left and right pair on
    // one spot, which that score cannot see.
    float pull_keep_side = 0.5f;
};

}  // namespace rs
