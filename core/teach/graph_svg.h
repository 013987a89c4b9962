// The rig graph as an SVG picture, for slides (issue #14): four columns (ORG, MCH, DEF, CTRL),
// each node a labelled box in evaluation order, a line from each of a node's inputs to it, and
// the path of a control (if given) in gold over the rest in grey.
#pragma once
#include "core/teach/rig_graph.h"

#include <string>

namespace rs {

std::string rig_graph_svg(const Rig& rig, const RigGraph& graph, const ControlPath* path = nullptr);

// Writes it atomically (core/base/atomic_write); InputError naming the path on failure.
void save_rig_graph_svg(const Rig& rig, const RigGraph& graph, const ControlPath* path, const std::string& file);

}  // namespace rs
