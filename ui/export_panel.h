// File > Export (glTF, FBX)...: a small window with the export's choices (path; format glTF
// binary, glTF or FBX, which the path's extension decides and the choice rewrites; rest or
// current pose; saved poses as animations; the animation clips, each ticked or not; 4 or 8
// influences), the report of what travels and what stays in
// RigStudio, and an Export button. Thin over core/document/document_export.h, which holds the
// logic (tests run it without a window).
#pragma once
#include "core/document/document_export.h"

#include <optional>
#include <set>
#include <string>

namespace rs {

// The window's own fields (view state, not the document's) and its cached plan.
struct ExportWindow {
    bool open = false;
    char path[1024] = "";
    bool rest = false, clips = false;
    bool animation_clips = true;  // the project's animation clips, baked (core/export/bake_clip.h)
    std::set<std::string> unticked;  // clips left out by name (a new clip comes ticked)
    int influences = 4;
    std::optional<ExportReport> report, written;  // the plan; the last export's report
    std::string why;
    std::string key;  // what the cached plan was made from
};

// Menu items for an open File menu: "Export (glTF, FBX)..." opens the export window.
void draw_export_menu_items(const Document& doc, ExportWindow& window);
// The export window, when open; call once a frame.
void draw_export_window(Document& doc, ExportWindow& window);

}  // namespace rs
