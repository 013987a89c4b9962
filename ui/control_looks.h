// How each control is drawn and whether it can be picked, from the view's choices: the inactive
// side of every IK/FK limb dimmed or hidden (View menu), every control hidden to look at the
// posed mesh alone (H).
#pragma once
#include "core/document/document.h"
#include "render/rig_drawing.h"
#include "ui/view_state.h"

#include <vector>

namespace rs {

std::vector<ControlLook> control_looks(const Document& doc, const ViewState& view);  // empty without a rig

}  // namespace rs
