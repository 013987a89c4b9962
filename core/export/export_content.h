// What an export writes, gathered once before any writer runs, so the glTF and the FBX writers
// carry the same skeleton, weights, bind pose, pose and clips: the deform skeleton, the current
// (or rest) pose as each joint's local translation and rotation, the inverse binds, the weights
// in the export's joint indices, the saved poses as clips, and the report.
#pragma once
#include "core/export/baked_clip.h"
#include "core/export/export_report.h"
#include "core/export/export_skeleton.h"
#include "core/export/export_weights.h"
#include "core/mesh/mesh.h"
#include "core/pose/named_pose.h"
#include "core/rig/rig.h"
#include "core/skin/skin_weights.h"

#include <string>
#include <vector>

namespace rs {

struct ExportOptions {
    bool rest = false;                 // the rest pose on the nodes instead of `pose`
    bool poses_as_animations = false;  // each library pose as a one-key animation
    int influences = 4;                // 4 or 8 slots per vertex
    std::vector<std::string> clips;    // the project's animation clips to bake, by name; {"all"}: every one
    bool keep_keys = true;             // glTF: joints one control drives keep its keys (keep_keys.h), not every frame
};

// Everything an export writes, gathered by the caller (core/project/scene_export.h gathers it
// from a scene): `mesh` built into `rig`, posed by `pose`, skinned by `weights` (bone index =
// skeleton joint, one entry per mesh vertex; at least `influences` slots to keep 8).
struct ExportInput {
    const Mesh& mesh;
    const Rig& rig;
    const RigPose& pose;
    const SkinWeights& weights;
    const std::vector<LibraryPose>& library;  // saved poses: clips with poses_as_animations
    json extras;                              // asset.extras.rigstudio: the project to reopen
    size_t widgets = 0;                       // widgets riding in the extras (for the report)
    std::vector<BakedClip> baked;             // animation clips, each a named animation (bake_clip.h)
};

// Everything the file will hold, computed before anything is written.
struct ExportContent {
    ExportSkeleton skeleton;
    LocalPose nodes;  // the pose on the joint nodes
    std::vector<glm::dmat4> inverse_binds;
    ExportWeights weights;
    std::vector<BakedClip> clips;  // saved poses (one frame each) for the glTF; the FBX adds the baked clips
    json project;  // the project to reopen (glTF: asset.extras.rigstudio)
    ExportReport report;
};

// Checks `input` against `options` and gathers the content for `path`. Throws
// InputError(path, problem) when it cannot be exported (see is_export_path for the formats).
ExportContent prepare_export(const ExportInput& input, const ExportOptions& options, const std::string& path);

bool is_export_path(const std::string& path);  // ends with .glb, .gltf or .fbx
bool is_fbx_path(const std::string& path);     // ends with .fbx

}  // namespace rs
