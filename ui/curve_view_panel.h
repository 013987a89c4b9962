// The curve view (issue #15), as Maya's Graph Editor: one keyed channel of the active control
// drawn as its curve (sampled per pixel by sample_curve, the evaluation playback uses, so
// stepped, linear and smooth show as they play), its keys as dots, the current frame as a red
// line, value and frame axes with labels. F (over the view) or "Frame all" fits the clip's range
// and the curve's values. Dragging a key dot changes its value and its time (whole frames, not
// past the neighbouring keys): live, one undo step per drag (Document::begin_key_drag). Opened
// from the timeline's "Curves" button or a channel-box field's right click > "Show curve".
#pragma once
#include "core/document/document.h"

namespace rs {

struct CurveView {
    bool open = false;
    int control = -1, channel = -1;  // what is shown (the active control, a channel 0..5)
    bool framed = false;             // false: frame all on the next draw
    float f0 = 1.0f, f1 = 24.0f;     // the frames shown, left to right
    float v0 = -1.0f, v1 = 1.0f;     // the values shown, bottom to top
    int selected_key = -1;           // an index into the curve's keys
    // A key drag: the key's frame now, where and with what it started, and the frames it may reach.
    bool dragging = false;
    float key_frame = 0.0f, grab_frame = 0.0f, grab_value = 0.0f, min_frame = 0.0f, max_frame = 0.0f;
    float grab_x = 0.0f, grab_y = 0.0f;
};

// Draws the window when open (rig mode only) and issues the Document's key edits.
void draw_curve_view(Document& doc, CurveView& view);

// The channel box's "Show curve" on a field: opens the view on that channel (0..5) of the
// active control at the next draw_curve_view (the channel box has no CurveView to hand).
void request_curve(int channel);

// The mouse is over the curve view: its F frames the curve, not the 3D view.
bool curve_view_hovered();

}  // namespace rs
