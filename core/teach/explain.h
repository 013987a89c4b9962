// Explain (issue #14): for one control, what it drives and how, in the rigging literature's
// words (the paper's IK/FK blend, pole vector, stretch, spline IK, driven keys, space switch),
// with the live numbers of every mechanism it takes part in. Plain data over an evaluated
// state: the viewport's overlays, the Explain panel and `rigstudio render --explain` all draw it.
#pragma once
#include "core/teach/mechanism_readout.h"

#include <string>
#include <vector>

namespace rs {

struct Explanation {
    int control = -1;
    std::string title;     // "L_legIk_ctrl: the leg's IK control"
    std::string text;      // one or two sentences on what it drives and how
    std::vector<TwoBoneIkReadout> two_bone;
    std::vector<SplineIkReadout> splines;
    std::vector<DrivenReadout> driven;
    std::vector<BlendReadout> blends;  // IK/FK blends and space switches
};

// The steps a control takes part in: two-bone IK where it is the limb's IK, pole or settings
// control; the spline its node starts or ends (or its module's, for a settings control); the
// driven curves of its attributes; the IK/FK blends of its limb and the space switches of its
// node (or its parent) or attributes. state must be evaluated with the same options.
Explanation explain_control(const Rig& rig, const RigPose& pose, const RigState& state, int control,
                            const EvaluateOptions& options = {});

// The numbers as short lines ("X 1.063 m > C: stretch 1.900"), for a panel or the command line;
// driven curves of attributes still at rest are summed up in one line.
std::vector<std::string> explanation_lines(const Rig& rig, const Explanation& e);

}  // namespace rs
