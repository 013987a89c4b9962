// The Document's animation state (its methods are in the "animation" section of
// core/document/document.h, implemented in document_anim.cpp): the current clip and frame,
// auto-key, playback, the key clipboard and the history of key edits.
//
// How keys and the pose live together: the clips are in the project, by control name, so a
// rebuild keeps them. Going to a frame samples the current clip into the pose: keyed controls
// take their curves' values, the others keep theirs (as in Maya). A key edit is one undo step
// holding the clips and the pose before and after; it shares the rig mode's Ctrl+Z with the
// pose edits, in the order they were made. With auto-key on, a pose edit (a drag, a field)
// keys the controls it changed at the current frame, as one undo step with the edit.
#pragma once
#include "core/anim/key_ops.h"
#include "core/document/undo_stack.h"

#include <optional>
#include <string>
#include <vector>

namespace rs {

struct KeyState {
    std::vector<Clip> clips;
    RigPose pose;
};
bool same_clips(const std::vector<Clip>& a, const std::vector<Clip>& b);  // names, ranges, fps, every key
inline bool same_state(const KeyState& a, const KeyState& b) { return same_pose(a.pose, b.pose) && same_clips(a.clips, b.clips); }

struct AnimSession {
    int clip = -1;           // index into the project's clips, -1 with none
    float frame = 1.0f;      // the current frame (playback makes it fractional)
    bool auto_key = false;
    bool playing = false, loop = true;
    Interpolation interp = Interpolation::Smooth;  // for new keys
    CopiedKeys clipboard;
    History<KeyState> history;
    // Per rig-mode undo step, in order: true for a key edit (history), false for a pose edit
    // (the pose history); the same for redo.
    std::vector<bool> undo_is_key, redo_is_key;
    std::optional<KeyState> drag_start;  // a curve-view key drag open: the state before it
    std::string drag_what;               // its last edit, reported when it ends
};

}  // namespace rs
