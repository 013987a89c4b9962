// The FBX document of an export (binary FBX 7.4, see fbx_binary.h for the encoding):
// - GlobalSettings: Y up, +Z front, +X across (FBX's and glTF's right-handed frame), and
//   UnitScaleFactor 100 (centimetres per unit): the file's unit is the metre, RigStudio's, so
//   Blender, which divides by 100 for its metres, imports at the size the glTF does;
// - Objects: the mesh Model with its Geometry (control points in the input's vertex order,
//   triangles, per-vertex normals, UVs with FBX's bottom-left origin, a material per triangle),
//   a Material per mesh material with its texture embedded (fbx_materials.h), a LimbNode Model
//   per exported joint with its pose (the current or the rest pose) in Lcl Translation and Lcl
//   Rotation, a Skin deformer with one Cluster per weighted joint (the vertices it moves and
//   their weights, Transform = the inverse bind, TransformLink = the joint's bind world), a
//   BindPose of every joint, and the clips as takes (fbx_takes.h);
// - Connections, and Definitions counting the objects of each type.
#pragma once
#include "core/export/export_content.h"
#include "core/export/fbx_binary.h"

#include <string>
#include <vector>

namespace rs {

// The top-level records of the file for `mesh` exported as `c`, its mesh object named `name`.
std::vector<FbxRecord> fbx_scene(const Mesh& mesh, const ExportContent& c, const std::string& name);

}  // namespace rs
