// Baked clips as glTF animations (see gltf_animation.h).
#include "core/export/gltf_animation.h"

#include "core/export/gltf_builder.h"


namespace rs {

void add_channel(tinygltf::Animation& anim, int input, int output, int node, const char* path, const char* interpolation) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = interpolation;
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = int(anim.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    anim.channels.push_back(channel);
}

void add_baked_animations(tinygltf::Model& model, const std::vector<BakedClip>& clips) {
    GltfBuilder gltf(model);
    for (const BakedClip& clip : clips) {
        const size_t frames = clip.frames.size();
        if (frames == 0) continue;
        const size_t joints = clip.frames[0].local.size();
        std::vector<float> time(frames);
        for (size_t f = 0; f < frames; ++f) time[f] = float(double(f) / clip.fps);
        const int input = gltf.add_array(time, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0);
        model.accessors[input].minValues = {time.front()};
        model.accessors[input].maxValues = {time.back()};
        // Joint-major arrays: each joint's frames are one accessor's run.
        std::vector<float> t(joints * frames * 3), r(joints * frames * 4);
        for (size_t e = 0; e < joints; ++e) {
            glm::dquat previous(1.0, 0.0, 0.0, 0.0);
            for (size_t f = 0; f < frames; ++f) {
                const JointTransform& j = clip.frames[f].local[e];
                glm::dquat q = j.rotation;
                if (f > 0 && glm::dot(q, previous) < 0.0) q = -q;  // the same rotation, on the previous one's side
                previous = q;
                const size_t k = e * frames + f;
                for (int a = 0; a < 3; ++a) t[k * 3 + a] = float(j.translation[a]);
                r[k * 4 + 0] = float(q.x), r[k * 4 + 1] = float(q.y), r[k * 4 + 2] = float(q.z), r[k * 4 + 3] = float(q.w);
            }
        }
        const int tview = gltf.add_view(t.data(), t.size() * 4, 0), rview = gltf.add_view(r.data(), r.size() * 4, 0);
        tinygltf::Animation anim;
        anim.name = clip.name;
        for (size_t e = 0; e < joints; ++e) {
            const int outputs[2] = {
                gltf.add_accessor(tview, e * frames * 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, frames),
                gltf.add_accessor(rview, e * frames * 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, frames)};
            const char* paths[2] = {"translation", "rotation"};
            for (int k = 0; k < 2; ++k) add_channel(anim, input, outputs[k], int(1 + e), paths[k], "LINEAR");
        }
        model.animations.push_back(anim);
    }
}

}  // namespace rs
