// Switching a mechanism off for teaching (issue #14): the rig re-evaluates without the pole
// vector, the stretch, the twist joints, the foot roll or the spline, so the student sees what
// each was for. The switches live in the teaching view only; they are turned into evaluation
// options (core/rig/evaluate.h) and never reach a pose, a project or an export.
#pragma once
#include "core/rig/evaluate.h"

#include <vector>

namespace rs {

struct TeachSwitches {
    bool pole = true;
    bool stretch = true;
    bool twist = true;      // the forearms' twist joints
    bool foot_roll = true;  // the reverse foot's footRoll driven keys
    bool spline = true;     // spine and neck spline IK
    bool all_on() const { return pole && stretch && twist && foot_roll && spline; }
};

// The evaluation options for the switches. The options point at the muted-attribute mask kept
// in this object, so they are valid while it lives (and is not changed).
class TeachEvaluation {
public:
    TeachEvaluation() = default;
    TeachEvaluation(const Rig& rig, const TeachSwitches& switches);
    EvaluateOptions options() const {
        EvaluateOptions o = options_;
        o.muted_attributes = muted_;
        return o;
    }
    const TeachSwitches& switches() const { return switches_; }

private:
    TeachSwitches switches_;
    std::vector<unsigned char> muted_;
    EvaluateOptions options_;
};

}  // namespace rs
