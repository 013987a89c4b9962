// The rig graph for teaching (issue #14): every node once, grouped by layer (ORG guides, MCH
// mechanism, DEF deform, CTRL controls) in the order the evaluation computes them, with what
// each one computes; and the path from a control to the deform joints it moves.
#pragma once
#include "core/rig/evaluate.h"

#include <array>
#include <string>
#include <vector>

namespace rs {

struct RigGraph {
    std::vector<int> order;               // every node once, in the order the steps first write them
    std::vector<int> writer;              // per node: the first step writing it (-1: none, it keeps its rest)
    std::vector<std::vector<int>> inputs;  // per node: the nodes its last writing step reads
    std::array<std::vector<int>, 4> by_layer;  // per Layer (Org, Mch, Def, Ctrl): nodes in evaluation order
};

// The nodes each step writes, in step order: read from the step's fields, except for custom
// steps (a module's own mechanism), whose written nodes are found by running the step once on
// a poisoned copy of the rest state.
std::vector<std::vector<int>> step_writes(const Rig& rig);

RigGraph build_rig_graph(const Rig& rig);

// One line on what a node computes ("two-bone IK: the upper bone, solved from ..."), for hovering.
std::string node_description(const Rig& rig, const RigGraph& graph, int node);

struct ControlPath {
    std::vector<int> nodes;          // nodes the control's channels reach, in evaluation order
    std::vector<int> deform_joints;  // skeleton joints among them (Rig::deform_nodes), sorted
};

// The nodes a control's translate and rotate channels move under this pose, found by following
// each step's inputs in program order as the evaluation does: an IK/FK blend at 0 or 100 reads
// one side only, a space switch its chosen space, a pivot matters only while its node turns.
// state is the pose's evaluation (for the driven turns). A control with neither channel moves
// nothing.
ControlPath control_path(const Rig& rig, const RigPose& pose, const RigState& state, int control,
                         const EvaluateOptions& options = {});

}  // namespace rs
