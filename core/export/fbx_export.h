// Exporting a rigged character as binary FBX 7.4 (issue #19), beside glTF: the same content
// (core/export/export_content.h: the deform skeleton, weights, bind pose, current or rest pose,
// saved poses as takes), laid out as fbx_scene.h describes, written atomically: a failure leaves
// no partial file and keeps an old one. FBX has no place for the project, so an FBX export does
// not reopen into widgets as a glTF export does.
#pragma once
#include "core/export/export_content.h"

#include <string>

namespace rs {

// What the export would carry, without writing anything. Throws InputError(path, problem).
ExportReport plan_fbx_export(const ExportInput& input, const ExportOptions& options, const std::string& path);

// Writes `path` (.fbx) and returns its report (with the file's size). Throws InputError(path,
// problem) on bad input or a failed write; nothing is left behind.
ExportReport write_fbx_export(const ExportInput& input, const ExportOptions& options, const std::string& path);

}  // namespace rs
