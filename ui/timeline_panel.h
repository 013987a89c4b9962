// The timeline under the viewport in rig mode (issue #15): the current clip (a list, a new one),
// its fps and range, the key interpolation, auto-key, playback (play/pause, loop, a frame or a
// key back and on, to the start and end), Set key (S) and Delete key, and the frame ruler with
// the current frame and the keys of the selected controls as ticks. A click or drag on the
// ruler scrubs; dragging a key tick moves those keys (one undo step). The onion skin (O): a
// checkbox with the ghosts before and after and the frames between them. Thin over the Document's
// animation commands; what it keeps is view state (the drag, the playback clock).
#pragma once
#include "core/document/document.h"
#include "core/document/onion_skin.h"

namespace rs {

inline constexpr float kTimelineHeight = 100.0f;  // above the status bar, between the side panels

struct TimelineView {
    double last_time = -1.0;  // the playback clock's last tick (glfwGetTime), -1 when stopped
    bool scrubbing = false;
    float dragged_key = -1.0f;  // the frame of the key tick being dragged, -1 when none
    float drag_to = -1.0f;      // where it would land
    char new_clip[64] = "walk";
};

// Draws the timeline (rig mode only) and issues the Document's commands. The onion skin's
// settings are the viewport's (O toggles them, ui/viewport_input.cpp); the timeline shows them.
void draw_timeline(Document& doc, TimelineView& view, OnionSettings& onion);

// O: the onion skin on or off, reported in the status bar.
void toggle_onion(Document& doc, OnionSettings& onion);

// Once a frame: moves the current frame by the time since the last call while playing.
void advance_playback(Document& doc, TimelineView& view, double now_seconds);

// The right-click menu on a channel-box field: key this channel (0..5) or attribute.
void channel_key_menu(Document& doc, int channel);
void attribute_key_menu(Document& doc, int attribute);

}  // namespace rs
