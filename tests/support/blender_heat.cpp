#include "support/blender_heat.h"

#include "core/skin/prune_weights.h"
#include "support/blender_client.h"

#include <nlohmann/json.hpp>

namespace rs::test {

namespace {

nlohmann::json scene_json(const Mesh& mesh, const std::vector<Bone>& bones) {
    nlohmann::json positions = nlohmann::json::array(), list = nlohmann::json::array();
    for (const glm::vec3& p : mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
    for (const Bone& b : bones)
        list.push_back({{"name", b.name}, {"head", {b.head.x, b.head.y, b.head.z}}, {"tail", {b.tail.x, b.tail.y, b.tail.z}},
                        {"parent", b.parent}, {"deform", b.deform}});
    return {{"positions", positions}, {"triangles", mesh.indices}, {"bones", list}};
}

// Blender's per-vertex lists as our weights, pruned as compute_skin_weights prunes.
SkinWeights pruned(const nlohmann::json& lists) {
    SkinWeights w;
    const int slots = w.slots;
    w.bones.assign(lists.size() * size_t(slots), 0);
    w.weights.assign(lists.size() * size_t(slots), 0.0f);
    std::vector<std::pair<int, float>> dense;
    for (size_t v = 0; v < lists.size(); ++v) {
        dense.clear();
        for (const auto& bw : lists[v]) dense.emplace_back(bw[0].get<int>(), bw[1].get<float>());
        if (dense.empty()) dense.emplace_back(0, 1.0f);
        prune_and_normalize(dense, slots, &w.bones[v * size_t(slots)], &w.weights[v * size_t(slots)], WeightParams{}.prune);
    }
    return w;
}

}  // namespace

BlenderWeights blender_bone_heat(const std::vector<BlenderInput>& inputs) {
    BlenderWeights r;
    const std::string dir = temp_dir();
    std::vector<std::string> args;
    for (size_t i = 0; i < inputs.size(); ++i) {
        const std::string in = dir + "/" + std::to_string(i) + ".in.json";
        write_file(in, scene_json(*inputs[i].mesh, inputs[i].bones).dump());
        args.insert(args.end(), {in, dir + "/" + std::to_string(i) + ".json"});
    }
    r.problem = detail::run_blender("bone_heat.py", args, dir);
    for (size_t i = 0; i < inputs.size() && r.problem.empty(); ++i) {
        const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/" + std::to_string(i) + ".json"), nullptr, false);
        if (!j.is_object() || !j.contains("weights") || j["weights"].size() != inputs[i].mesh->vertex_count())
            r.problem = "bone_heat.py wrote no weights for every vertex of input " + std::to_string(i);
        else
            r.weights.push_back(pruned(j["weights"]));
    }
    return r;
}

}  // namespace rs::test
