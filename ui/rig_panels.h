// The rig-mode panels: the outliner (modules and their controls), the channel box (the active
// control's channels and attributes, within their ranges, and the matched IK/FK switch) and
// the pose library (thumbnails; apply, apply mirrored, blend in, apply as keys, save, import,
// export).
#pragma once
#include "core/document/document.h"
#include "ui/thumbnail_textures.h"
#include "ui/view_state.h"

namespace rs {

inline constexpr float kRigPanelWidth = 300.0f;  // the channel box and poses, on the right

void draw_outliner(Document& doc, float height_fraction);  // of the space left in the window
void draw_rig_side_panel(Document& doc, ViewState& view, ThumbnailTextures& thumbnails);

}  // namespace rs
