// File > Export glTF...: a small window with the export's choices (path, rest or current pose,
// saved poses as animations, 4 or 8 influences), the report of what travels and what stays in
// RigStudio, and an Export button. Thin over core's plan_export and export_scene; the functions
// below the drawing ones hold the logic, so tests can run it without a window.
#pragma once
#include "core/project/scene_export.h"
#include "ui/editor.h"

#include <optional>
#include <string>

namespace rs {

// Menu items for an open File menu: "Export glTF..." opens the export window.
void draw_export_menu_items(Editor& editor);
// The export window, when open; call once a frame.
void draw_export_window(Editor& editor);

struct ExportChoices {
    std::string path;
    ExportOptions options;
};

// Next to the project (or the mesh): STEM_rigged.glb.
std::string default_export_path(const Editor& editor);

// What exporting the editor's rig now would carry, or nullopt with the reason in `why` (no rig
// yet, widgets moved since the build, weights still computing, a bad path).
std::optional<ExportReport> plan_editor_export(const Editor& editor, const ExportChoices& choices, std::string* why);

// Exports the built rig in the editor's current pose. Uses the background weights when ready
// with enough influences, else binds them now, on this thread (a fraction of a second). The
// outcome goes to the status bar and the messages; nullopt on failure (nothing written).
std::optional<ExportReport> export_editor(Editor& editor, const ExportChoices& choices);

}  // namespace rs
