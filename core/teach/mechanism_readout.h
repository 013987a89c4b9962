// The live numbers of a rig's mechanisms, read from an evaluated state with the very inputs the
// evaluation gave its solvers (core/rig/evaluate.h), so what the teaching view shows is what
// the rig computed: two-bone IK (paper 9.2 to 9.4), spline IK (7.3), driven keys (9.6, the foot
// roll of 10), IK/FK blends and space switches.
#pragma once
#include "core/rig/evaluate.h"

#include <array>
#include <vector>

namespace rs {

struct TwoBoneIkReadout {
    int step = -1;                        // index into Rig::steps
    int upper = -1, lower = -1, end = -1;  // the IK chain's nodes
    glm::vec3 root{0.0f}, mid{0.0f}, end_position{0.0f}, target{0.0f}, pole{0.0f};  // world
    float a = 0.0f, b = 0.0f;  // rest lengths of the upper and lower bone
    float c = 0.0f;            // the chain's length A + B
    float x = 0.0f;            // distance from the root to the target
    float stretch = 1.0f;      // 1 while X <= C, else X / C when stretch is on (the solver's bone scale)
    bool stretch_on = false;
    bool pole_on = true;       // false: the pole is the default plane's (teaching switch)
    glm::vec3 pole_normal{0.0f};  // unit normal of the pole plane (root, target, pole)
    glm::vec3 pole_vector{0.0f};  // from the root-target line to the pole, perpendicular to it
    float lock = 0.0f;            // elbow/knee lock weight 0..1
    glm::vec3 lock_pull{0.0f};    // how far the lock moved the mid: solved mid - the unlocked mid
    bool reached = false;
};

struct SplineIkReadout {
    int step = -1;
    CubicBezier curve;           // control points p0..p3
    float arc_length = 0.0f;     // C, the posed curve
    float rest_length = 0.0f;    // C0
    float scale = 1.0f;          // S = C / C0 with stretch on, else 1
    bool stretch_on = false;
    std::vector<int> joints;     // nodes along the curve
    std::vector<float> params;   // their Bezier parameters t_j
    std::vector<glm::vec3> positions;  // B(t_j), or past p3 on the end tangent
};

struct DrivenReadout {
    int step = -1;
    int attribute = -1, node = -1, axis = 0;
    float input = 0.0f, output = 0.0f;  // the attribute's value, the curve's value there (degrees)
    bool muted = false;                 // switched off for teaching: the joint does not get it
    std::vector<glm::vec2> samples;     // (input, output) across the attribute's range, for plotting
};

struct BlendReadout {
    int step = -1;
    int node = -1;                 // the node written
    std::array<int, 3> candidates{-1, -1, -1};  // nodes whose transforms it chooses or blends between
    std::array<glm::mat4, 3> candidate_world{glm::mat4(1.0f), glm::mat4(1.0f), glm::mat4(1.0f)};
    int count = 2;
    int attribute = -1;
    float weight = 0.0f;           // 0..1 towards the second candidate (blends), or the chosen index
    bool choice = false;           // a space switch by choice (weight is the index)
    bool ik_fk = false;            // an IK/FK blend (BlendStep) rather than a space switch
};

TwoBoneIkReadout read_two_bone_ik(const Rig& rig, const RigPose& pose, const RigState& state, int step,
                                  const EvaluateOptions& options = {});
SplineIkReadout read_spline_ik(const Rig& rig, const RigPose& pose, const RigState& state, int step,
                               const EvaluateOptions& options = {});
DrivenReadout read_driven(const Rig& rig, const RigPose& pose, int step, const EvaluateOptions& options = {},
                          int sample_count = 49);
BlendReadout read_blend(const Rig& rig, const RigPose& pose, const RigState& state, int step);

}  // namespace rs
