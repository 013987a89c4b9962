#include "core/skin/rig_binding.h"
#include "core/skin/heat_weights.h"
#include "core/skin/prune_weights.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

// The child a joint's X axis aims at (either sign: right joints aim away from it).
int aimed_child(const Skeleton& s, int j) {
    int best = -1;
    float best_dot = 0.5f;
    const glm::vec3 x(s.joints[j].rest[0]);
    for (size_t c = 0; c < s.joints.size(); ++c) {
        if (s.joints[c].parent != j || s.joints[c].widget.empty()) continue;
        const glm::vec3 d = s.joints[c].position() - s.joints[j].position();
        const float len = glm::length(d);
        if (len <= 0.0f) continue;
        const float dot = std::fabs(glm::dot(d / len, x));
        if (dot > best_dot) {
            best_dot = dot;
            best = int(c);
        }
    }
    return best;
}

struct TwistChain {
    int bone = -1;            // the twisting bone (the forearm's elbow joint)
    glm::vec3 head, tail;     // the bone's segment
    std::vector<std::pair<int, float>> joints;  // (joint, place along the bone), sorted, starting with (bone, 0)
};

std::vector<TwistChain> twist_chains(const Skeleton& s, const std::vector<Bone>& bones) {
    std::vector<TwistChain> chains;
    for (size_t j = 0; j < s.joints.size(); ++j) {
        if (!s.joints[j].widget.empty() || s.joints[j].parent < 0) continue;  // twist joints come from modules
        const int parent = s.joints[j].parent;
        auto it = std::find_if(chains.begin(), chains.end(), [&](const TwistChain& c) { return c.bone == parent; });
        if (it == chains.end()) {
            chains.push_back({parent, bones[parent].head, bones[parent].tail, {{parent, 0.0f}}});
            it = chains.end() - 1;
        }
        const glm::vec3 d = it->tail - it->head;
        const float t = glm::dot(s.joints[j].position() - it->head, d) / std::max(glm::dot(d, d), 1e-20f);
        it->joints.emplace_back(int(j), std::clamp(t, 0.0f, 1.0f));
    }
    for (TwistChain& c : chains)
        std::sort(c.joints.begin(), c.joints.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return chains;
}

// Hat weights of parameter t over the places: linear between neighbours, the last holding to 1.
void hat_weights(const std::vector<std::pair<int, float>>& places, float t, std::vector<float>& out) {
    out.assign(places.size(), 0.0f);
    if (t >= places.back().second) {
        out.back() = 1.0f;
        return;
    }
    for (size_t i = 0; i + 1 < places.size(); ++i) {
        const float a = places[i].second, b = places[i + 1].second;
        if (t < b) {
            const float u = b > a ? (t - a) / (b - a) : 1.0f;
            out[i] = 1.0f - std::clamp(u, 0.0f, 1.0f);
            out[i + 1] = 1.0f - out[i];
            return;
        }
    }
}

}  // namespace

std::vector<Bone> skeleton_bones(const Skeleton& s) {
    std::vector<Bone> bones(s.joints.size());
    for (size_t j = 0; j < s.joints.size(); ++j) {
        const Joint& joint = s.joints[j];
        Bone& b = bones[j];
        b.name = joint.name;
        b.head = b.tail = joint.position();
        b.parent = joint.parent;
        const int child = aimed_child(s, int(j));
        if (child >= 0) b.tail = s.joints[child].position();
        // The root sits on the ground under the hips: moving it moves everything, deforming
        // nothing of its own. Tips have no bone; twist joints share their forearm's weight.
        b.deform = joint.deform && child >= 0 && joint.parent >= 0 && !joint.widget.empty();
    }
    return bones;
}

void share_twist_weights(const Skeleton& s, const std::vector<glm::vec3>& positions, SkinWeights& w) {
    const std::vector<Bone> bones = skeleton_bones(s);
    const std::vector<TwistChain> chains = twist_chains(s, bones);
    if (chains.empty()) return;
    const int k = w.slots;
    std::vector<std::pair<int, float>> dense;
    std::vector<float> hats;
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        uint16_t* b = &w.bones[v * k];
        float* f = &w.weights[v * k];
        bool touched = false;
        dense.clear();
        for (int i = 0; i < k; ++i) {
            if (f[i] <= 0.0f) continue;
            const auto chain = std::find_if(chains.begin(), chains.end(), [&](const TwistChain& c) { return c.bone == b[i]; });
            if (chain == chains.end()) {
                dense.emplace_back(b[i], f[i]);
                continue;
            }
            const glm::vec3 d = chain->tail - chain->head;
            const float t = std::clamp(glm::dot(positions[v] - chain->head, d) / std::max(glm::dot(d, d), 1e-20f), 0.0f, 1.0f);
            hat_weights(chain->joints, t, hats);
            for (size_t h = 0; h < hats.size(); ++h)
                if (hats[h] > 0.0f) dense.emplace_back(chain->joints[h].first, f[i] * hats[h]);
            touched = true;
        }
        if (touched) prune_and_normalize(dense, k, b, f);
    }
}

SkinWeights bind_skin(const Mesh& mesh, const Skeleton& skeleton, const WeightOptions& options, WeightReport* report,
                      const WeightParams& params) {
    WeightOptions o = options;
    o.params = params;
    SkinWeights w = compute_skin_weights(mesh, skeleton_bones(skeleton), o, report);
    share_twist_weights(skeleton, mesh.positions, w);
    return w;
}

std::vector<glm::mat4> inverse_bind_matrices(const Skeleton& s) {
    std::vector<glm::mat4> out;
    out.reserve(s.joints.size());
    for (const Joint& j : s.joints) out.push_back(glm::inverse(j.rest));
    return out;
}

}  // namespace rs
