// The timeline under the viewport in rig mode (issue #15): the current clip (a list, a new one),
// its fps and range, the key interpolation, auto-key, playback (play/pause, loop, a frame or a
// key back and on, to the start and end), Set key (S) and Delete key, and the frame ruler with
// the current frame and the keys of the selected controls as ticks. A click or drag on the
// ruler scrubs; dragging a key tick moves those keys (one undo step). The onion skin (O): a
// checkbox with the ghosts before and after and the frames between them. "Rows" expands the
// dope sheet: a row per selected control (every keyed control with none selected), named on the
// left, with its key ticks; a click on a tick selects that key (frame and control) and goes to
// its frame, a drag moves that control's keys on that frame (one undo step). "Curves" opens the
// curve view (ui/curve_view_panel.h). Thin over the Document's animation commands; what it keeps
// is view state (the drags, the playback clock). The 3D view ends above it (timeline_height).
#pragma once
#include "core/document/document.h"
#include "core/document/onion_skin.h"
#include "ui/curve_view_panel.h"

#include <string>

namespace rs {

inline constexpr float kTimelineHeight = 100.0f;  // collapsed, above the status bar, between the side panels
inline constexpr float kDopeRowHeight = 18.0f;   // one dope sheet row
inline constexpr int kDopeRowsShown = 8;         // more scroll with the wheel

struct TimelineView {
    double last_time = -1.0;  // the playback clock's last tick (glfwGetTime), -1 when stopped
    bool scrubbing = false;
    float dragged_key = -1.0f;  // the frame of the key tick being dragged, -1 when none
    float drag_to = -1.0f;      // where it would land
    char new_clip[64] = "walk";
    bool rows = false;          // the dope sheet expanded
    int row_scroll = 0;         // the first row shown
    std::string key_control;    // the dope sheet's selected key: its control and frame (-1: none)
    float key_frame = -1.0f;
    std::string row_drag;       // the control whose tick is being dragged ("" when none)
    float row_from = -1.0f, row_to = -1.0f;  // that tick's frame and where it would land
    CurveView curve;            // the curve view's state
};

// The timeline's height in ImGui pixels (it grows with the dope sheet's rows); 0 outside rig mode.
float timeline_height(const Document& doc, const TimelineView& view);

// Draws the timeline (rig mode only) and issues the Document's commands. The onion skin's
// settings are the viewport's (O toggles them, ui/viewport_input.cpp); the timeline shows them.
void draw_timeline(Document& doc, TimelineView& view, OnionSettings& onion);

// O: the onion skin on or off, reported in the status bar.
void toggle_onion(Document& doc, OnionSettings& onion);

// Once a frame: moves the current frame by the time since the last call while playing.
void advance_playback(Document& doc, TimelineView& view, double now_seconds);

// The right-click menu on a channel-box field: key this channel (0..5) or attribute; for a
// channel also "Show curve" (the curve view on it).
void channel_key_menu(Document& doc, int channel);
void attribute_key_menu(Document& doc, int attribute);

}  // namespace rs
