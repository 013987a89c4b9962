// A scene's skin weights for a built rig, as the command line and the export use them: the
// automatic weights (bind_skin) with the project's painted weights written over them, and
// weights brought from a file (`--weights WEIGHTS.json`) made the project's painted weights.
#pragma once
#include "core/project/scene.h"
#include "core/rig/rig.h"

#include <string>
#include <vector>

namespace rs {

std::vector<std::string> joint_names(const Skeleton& skeleton);

// bind_skin with `influences`, then the project's painted weights (if any) over it; what could
// not be kept (renamed joints, another mesh) goes to `notes`.
SkinWeights scene_weights(const Scene& scene, const Rig& rig, int influences, std::vector<std::string>* notes);

// Reads a weights file (the layout of `rigstudio weights --out`) and makes it the project's
// painted weights, stored against the automatic ones (`automatic`: bind_skin of this rig).
// Throws InputError(path, ...) when its vertex count is not the mesh's or it names a bone that
// is not a joint of the rig.
void import_weights_file(Scene& scene, const Rig& rig, const SkinWeights& automatic, const std::string& path);

}  // namespace rs
