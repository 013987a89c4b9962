// The clip menu at the end of the timeline's clip combo (issue #15): a name field, then New
// (a clip with that name), Rename (the current clip to it), Duplicate and Delete (the current
// clip), each an undoable Document command (core/document/document_clips.cpp). A refused name
// (empty, "all", a comma, another clip's) is reported and shown under the field. The range and
// fps are the timeline row's fields, also undoable commands. Thin: the typed name is the
// caller's view state.
#pragma once
#include "core/document/document.h"

#include <cstddef>

namespace rs {

// Call between ImGui::BeginCombo and EndCombo, after the list of clips.
void draw_clip_menu(Document& doc, char* name, size_t name_size);

}  // namespace rs
