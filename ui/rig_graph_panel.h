// The rig graph window (issue #14, key G): every node of the rig in four columns by layer
// (ORG guides, MCH mechanism, DEF deform, CTRL controls), each in evaluation order, with the
// path from the active control to the deform joints it moves highlighted. Clicking a control's
// node selects the control, any other node is ringed in the viewport; hovering one says what
// it computes.
#pragma once
#include "ui/teach_panel.h"

namespace rs {

void draw_rig_graph_panel(Document& doc, TeachView& teach);

}  // namespace rs
