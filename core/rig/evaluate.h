// Evaluating a rig: the steps of the rig's program run in order over the preallocated state,
// as an ozz job does: no allocation, no look-up by name, the same pose giving the same bits.
#pragma once
#include "core/rig/rig.h"
#include "core/rig/spline_ik.h"
#include "core/rig/two_bone_ik.h"

#include <cstddef>
#include <span>

namespace rs {

// Mechanisms the teaching view switches off so a student sees what each one was for. An
// evaluation option only: it is never part of a pose, a project or an export, and the default
// (everything on) is the rig itself.
struct EvaluateOptions {
    bool pole = true;     // off: two-bone IK bends in its default plane (default_pole below)
    bool stretch = true;  // off: IK limbs and spline chains keep their rest lengths, whatever the attribute says
    bool twist = true;    // off: twist joints take none of the twist (they turn with the bone above)
    bool spline = true;   // off: spline chains stay rigid on their start control, as at rest
    // Per attribute (empty: none), nonzero: the driven curves it drives are skipped (foot roll off).
    std::span<const unsigned char> muted_attributes;
};

// Evaluates the pose into state.world (state must be resized for this rig). Deterministic.
void evaluate(const Rig& rig, const RigPose& pose, RigState& state);
void evaluate(const Rig& rig, const RigPose& pose, RigState& state, const EvaluateOptions& options);

// Runs only steps [first, last) (state.driven is not reset): for tools that look at the program
// step by step. Running [0, size) after resetting state.driven is evaluate().
void evaluate_steps(const Rig& rig, const RigPose& pose, RigState& state, size_t first, size_t last,
                    const EvaluateOptions& options = {});

// The inputs the evaluation gives a two-bone IK step's solver, from the state its earlier steps
// left (the teaching view reads the very numbers the rig solved with). With the pole off the
// pole is default_pole.
TwoBoneIkInput two_bone_ik_input(const Rig& rig, const RigPose& pose, const RigState& state, const TwoBoneIkStep& step,
                                 const EvaluateOptions& options = {});
// The pole without a pole control: the rest chain's bend direction (the rest mid's offset from
// the rest root-end line), turned as the limb's parent has turned since rest, one chain length
// from the root. The mid then stays in the plane of that direction and the target.
glm::vec3 default_pole(const Rig& rig, const RigState& state, const TwoBoneIkStep& step);
// The hock spring (TwoBoneIkStep::spring): turns world[step.target] about the spring pivot so
// that the hock folds (or straightens) by spring% of the mid joint's fold (or straightening)
// since rest: phi = w * (rest angle - angle(x(phi))), x the root-target distance with the
// target turned by phi, solved by bisection; no-op without a spring or at 0%.
void spring_target(const Rig& rig, const RigPose& pose, RigState& state, const TwoBoneIkStep& step);

// The spline IK solver's inputs: the Bezier curve from the start and end controls as they are
// in the state, the rest lengths, and the stretch switch.
SplineIkInput spline_ik_input(const Rig& rig, const RigPose& pose, const RigState& state, const SplineIkStep& step,
                              const EvaluateOptions& options = {});

}  // namespace rs
