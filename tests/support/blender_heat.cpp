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

}  // namespace

BlenderWeights blender_bone_heat(const Mesh& mesh, const std::vector<Bone>& bones, int slots) {
    BlenderWeights r;
    const std::string dir = temp_dir(), in = dir + "/scene.json", out = dir + "/weights.json";
    write_file(in, scene_json(mesh, bones).dump());
    r.problem = detail::run_blender("bone_heat.py", {in, out}, dir);
    if (!r.problem.empty()) return r;
    const nlohmann::json j = nlohmann::json::parse(read_file(out), nullptr, false);
    if (!j.is_object() || !j.contains("weights") || j["weights"].size() != mesh.vertex_count()) {
        r.problem = "bone_heat.py wrote no weights for every vertex";
        return r;
    }
    r.weights.slots = slots;
    r.weights.bones.assign(mesh.vertex_count() * size_t(slots), 0);
    r.weights.weights.assign(mesh.vertex_count() * size_t(slots), 0.0f);
    std::vector<std::pair<int, float>> dense;
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
        dense.clear();
        for (const auto& bw : j["weights"][v]) dense.emplace_back(bw[0].get<int>(), bw[1].get<float>());
        if (dense.empty()) dense.emplace_back(0, 1.0f);
        prune_and_normalize(dense, slots, &r.weights.bones[v * size_t(slots)], &r.weights.weights[v * size_t(slots)]);
    }
    return r;
}

}  // namespace rs::test
