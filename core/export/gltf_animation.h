// Baked clips (baked_clip.h) as glTF animations: one named animation per clip, a time input of
// (frame - first) / fps seconds shared by its channels, and per exported joint a LINEAR
// translation sampler and a LINEAR rotation sampler (quaternions kept on one hemisphere from
// frame to frame, so the slerp between two frames is the short way, as the rig moved); a joint's
// channel kept as keys (baked_clip.h, keep_keys.h) has its own times and sampler instead.
#pragma once
#include "core/export/baked_clip.h"

#include <tiny_gltf.h>

#include <vector>

namespace rs {

// One sampler over the `input` times with its channel, moving node `node`'s `path`
// ("translation", "rotation") by the `output` accessor.
void add_channel(tinygltf::Animation& anim, int input, int output, int node, const char* path, const char* interpolation);

// Appends the animations to `model`, whose node 1 + e is exported joint e (gltf_export.cpp's
// layout) and whose buffer 0 holds the data (GltfBuilder).
void add_baked_animations(tinygltf::Model& model, const std::vector<BakedClip>& clips);

}  // namespace rs
