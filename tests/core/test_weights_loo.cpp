// The constants and bone treatments of the automatic weights (core/skin/weight_params.h) are
// the leave-one-out choice over the 14 skinned shared characters: the grid of
// tests/support/weight_references.cpp is scored on all of them, each is held out in turn and
// scored under the setting chosen on the other 13. The defaults must be the setting chosen on
// all 14, below Blender's figure on each of them, and the held-out figures are asserted (the
// issue's targets are below Blender's on at least 12 and never 0.05 above; today 13, and
// 0.030 above on ModularMen).
#include "support/test_support.h"
#include "support/weight_references.h"

#include <iostream>

using namespace rs;

TEST(WeightsLeaveOneOut, TheDefaultsAreTheChoiceAndHoldOnHeldOutCharacters) {
    RS_REQUIRE_SHARED_ASSET(probe, "CesiumMan.glb");
    const std::vector<test::WeightCase> cases = test::load_weight_cases();
    ASSERT_EQ(cases.size(), 14u);
    const std::vector<WeightParams> grid = test::weight_grid();
    const std::vector<std::vector<double>> scores = test::grid_scores(grid, cases);
    const test::LeaveOneOut loo = test::leave_one_out(scores, cases);
    const WeightParams chosen = grid[loo.all_in], defaults;
    EXPECT_EQ(chosen.heat, defaults.heat);
    EXPECT_EQ(chosen.normal_bias, defaults.normal_bias);
    EXPECT_EQ(chosen.leaf_stops_at_heads, defaults.leaf_stops_at_heads);
    EXPECT_EQ(chosen.drop_outside_parents, defaults.drop_outside_parents);
    EXPECT_EQ(chosen.branches, defaults.branches);
    EXPECT_EQ(chosen.rigid_share, defaults.rigid_share);
    double held = 0.0, all = 0.0;
    int below = 0;
    for (size_t c = 0; c < cases.size(); ++c) {
        EXPECT_LT(scores[loo.all_in][c], cases[c].blender_l1) << cases[c].name;
        std::cout << cases[c].name << ": all-in " << scores[loo.all_in][c] << ", held out " << loo.held_out[c] << " (Blender "
                  << cases[c].blender_l1 << ")\n";
        held += loo.held_out[c], all += scores[loo.all_in][c];
        below += loo.held_out[c] < cases[c].blender_l1;
        EXPECT_LT(loo.held_out[c], cases[c].blender_l1 + 0.05) << cases[c].name;
    }
    std::cout << "mean all-in " << all / 14.0 << ", leave-one-out " << held / 14.0 << ", held out below Blender on " << below << "\n";
    EXPECT_GE(below, 13);
    EXPECT_LT(held / 14.0, 0.37);  // 0.364 today (0.356 all-in); before the treatments and the choice, 0.451 all-in
}
