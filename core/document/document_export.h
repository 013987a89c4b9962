// Exporting the document's built rig as glTF, as File > Export glTF does: the plan (the
// report of what would travel, or why it cannot export yet) and the export itself.
#pragma once
#include "core/document/document.h"
#include "core/project/scene_export.h"

#include <optional>
#include <string>

namespace rs {

struct ExportChoices {
    std::string path;
    ExportOptions options;
};

// Next to the project (or the mesh): STEM_rigged.glb.
std::string default_export_path(const Document& doc);

// What exporting the document's rig now would carry, or nullopt with the reason in `why` (no
// rig yet, widgets moved since the build, weights still computing, a bad path).
std::optional<ExportReport> plan_document_export(const Document& doc, const ExportChoices& choices, std::string* why);

// Exports the built rig in the document's current pose. Uses the background weights when ready
// with enough influences, else binds them now, on this thread (a fraction of a second). The
// outcome goes to the document's status and messages; nullopt on failure (nothing written).
std::optional<ExportReport> export_document(Document& doc, const ExportChoices& choices);

}  // namespace rs
