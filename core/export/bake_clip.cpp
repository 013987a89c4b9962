// Baking a clip for export (see bake_clip.h).
#include "core/export/bake_clip.h"

#include "core/anim/sample_clip.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_skinning.h"

namespace rs {

BakedClip bake_clip(const Rig& rig, const ExportSkeleton& skeleton, const Clip& clip, const RigPose& base) {
    BakedClip baked;
    baked.name = clip.name;
    baked.fps = clip.fps;
    const BoundClip bound = bind_clip(rig, clip);
    RigPose pose = base;
    RigState state;
    state.resize(rig);
    std::vector<glm::mat4> world(rig.skeleton.joints.size());
    baked.frames.reserve(size_t(clip.frame_count()));
    for (int f = clip.start; f <= clip.end; ++f) {
        sample_bound_clip(bound, float(f), pose);
        evaluate(rig, pose, state);
        joint_worlds(rig, state, world);
        baked.frames.push_back(local_pose(skeleton, world));
    }
    return baked;
}

}  // namespace rs
