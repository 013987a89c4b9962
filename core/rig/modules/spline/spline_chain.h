// The spline IK mechanism the spine and the neck share (not a module type of its own): curve
// nodes for a chain of joints, driven from a start to an end control node (see the .cpp).
#pragma once
#include "core/rig/rig_builder.h"

#include <string>
#include <vector>

namespace rs {

struct ModuleContext;

// Curve nodes for `chain` (skeleton joints, parent to child, 2..16) driven from the start to
// the end control node; returns each joint's curve node. `stretch` and `twist` are
// attributes (-1 for none).
std::vector<int> add_spline_ik(RigBuilder& b, const ModuleContext& ctx, const std::string& prefix,
                               const std::vector<int>& chain, int start_control_node, int end_control_node,
                               int stretch, int twist);

}  // namespace rs
