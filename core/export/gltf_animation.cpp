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

namespace {

int add_times(GltfBuilder& gltf, const std::vector<float>& time) {
    const int input = gltf.add_array(time, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 0);
    gltf.model().accessors[input].minValues = {time.front()};
    gltf.model().accessors[input].maxValues = {time.back()};
    return input;
}

// A kept channel (keep_keys.h): its own times, its values (or tangent, value, tangent triplets).
void add_kept_channel(GltfBuilder& gltf, tinygltf::Animation& anim, const KeptChannel& c, int node, bool rotation) {
    std::vector<float> v;
    for (const glm::dvec4& x : c.values)
        for (int a = 0; a < (rotation ? 4 : 3); ++a) v.push_back(float(x[a]));
    const int output = gltf.add_array(v, TINYGLTF_COMPONENT_TYPE_FLOAT, rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, 0);
    add_channel(anim, add_times(gltf, c.times), output, node, rotation ? "rotation" : "translation", gltf_interpolation(c.interp));
}

bool kept(const std::vector<KeptChannel>& keys, size_t e) { return e < keys.size() && !keys[e].empty(); }

}  // namespace

void add_baked_animations(tinygltf::Model& model, const std::vector<BakedClip>& clips) {
    GltfBuilder gltf(model);
    for (const BakedClip& clip : clips) {
        const size_t frames = clip.frames.size();
        if (frames == 0) continue;
        const size_t joints = clip.frames[0].local.size();
        std::vector<float> time(frames);
        for (size_t f = 0; f < frames; ++f) time[f] = float(double(f) / clip.fps);
        // Joint-major arrays of the baked channels: each one's frames are one accessor's run.
        std::vector<float> t, r;
        std::vector<size_t> t_run(joints, 0), r_run(joints, 0);  // its first element
        for (size_t e = 0; e < joints; ++e) {
            if (!kept(clip.translation_keys, e)) {
                t_run[e] = t.size() / 3;
                for (size_t f = 0; f < frames; ++f)
                    for (int a = 0; a < 3; ++a) t.push_back(float(clip.frames[f].local[e].translation[a]));
            }
            if (kept(clip.rotation_keys, e)) continue;
            r_run[e] = r.size() / 4;
            glm::dquat previous(1.0, 0.0, 0.0, 0.0);
            for (size_t f = 0; f < frames; ++f) {
                glm::dquat q = clip.frames[f].local[e].rotation;
                if (f > 0 && glm::dot(q, previous) < 0.0) q = -q;  // the same rotation, on the previous one's side
                previous = q;
                r.insert(r.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
            }
        }
        const int input = t.empty() && r.empty() ? -1 : add_times(gltf, time);
        const int tview = t.empty() ? -1 : gltf.add_view(t.data(), t.size() * 4, 0);
        const int rview = r.empty() ? -1 : gltf.add_view(r.data(), r.size() * 4, 0);
        tinygltf::Animation anim;
        anim.name = clip.name;
        for (size_t e = 0; e < joints; ++e) {
            const int node = int(1 + e);
            if (kept(clip.translation_keys, e)) add_kept_channel(gltf, anim, clip.translation_keys[e], node, false);
            else add_channel(anim, input, gltf.add_accessor(tview, t_run[e] * 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, frames), node, "translation", "LINEAR");
            if (kept(clip.rotation_keys, e)) add_kept_channel(gltf, anim, clip.rotation_keys[e], node, true);
            else add_channel(anim, input, gltf.add_accessor(rview, r_run[e] * 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, frames), node, "rotation", "LINEAR");
        }
        model.animations.push_back(anim);
    }
}

}  // namespace rs
