// A pose library thumbnail: the mesh skinned into the pose, drawn off-screen in a 3/4 view
// (the perspective view: 30 degrees round from the front, 15 degrees from above) framed on
// the posed mesh, opaque, without grid, widgets or controls.
#pragma once
#include "core/project/scene.h"
#include "core/rig/rig.h"
#include "core/skin/skin_weights.h"

#include <string>

namespace rs {

// PNG bytes of a size x size image. Needs a current GL 3.3 context (create_gl_window hidden);
// `weights` bind the scene's mesh to the rig's skeleton (bind_skin), bone index = joint index;
// weights for another vertex count are std::invalid_argument.
std::string render_pose_thumbnail(const Scene& scene, const Rig& rig, const RigPose& pose, const SkinWeights& weights,
                                  int size = 128);

}  // namespace rs
