// Exporting a rigged character as glTF 2.0 that every engine and DCC loads with the same
// deformation as in RigStudio (issue #6):
// - one skinned mesh in the input's vertex order with its normals, UVs, materials and textures,
//   JOINTS_0/WEIGHTS_0 (and JOINTS_1/WEIGHTS_1 with 8 influences), weights summing to 1;
// - the deform skeleton only, as nodes with translation, rotation and scale 1 under one root,
//   and a skin with its inverse bind matrices (the bind pose) and that root as skeleton;
// - the current pose on the nodes (or the rest pose), and each saved library pose as a named
//   animation with one keyframe when asked; animation clips baked at their fps as named
//   animations with LINEAR samplers (gltf_animation.h), a joint one control drives keeping
//   that control's keys (keep_keys.h);
// - the project (widgets, template, options, pose, pose library) in asset.extras.rigstudio, so
//   open_scene on the file restores the widgets and the rig rebuilds identically.
// A .glb is binary; a .gltf embeds its buffer as a data URI, so either is one file, written
// atomically: a failure leaves no partial file and keeps an old one.
#pragma once
#include "core/export/export_content.h"

#include <string>

namespace rs {

// What the export would carry, without writing anything. Throws InputError(path, problem)
// when it cannot be exported.
ExportReport plan_gltf_export(const ExportInput& input, const ExportOptions& options, const std::string& path);

// Writes the export to `path` (.glb or .gltf) and returns its report (with the file's size).
// Throws InputError(path, problem) on bad input or a failed write; nothing is left behind.
ExportReport write_gltf_export(const ExportInput& input, const ExportOptions& options, const std::string& path);

}  // namespace rs
