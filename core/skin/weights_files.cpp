#include "core/skin/weights_files.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/base/json_util.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace rs {

std::vector<Bone> load_skeleton_bones(const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.is_object() || !j.contains("joints") || !j["joints"].is_array() || j["joints"].empty())
        throw InputError(path, "not a skeleton file (no \"joints\" array)");
    std::vector<Bone> bones;
    for (const json& b : j["joints"]) {
        Bone bone;
        bone.name = b.value("name", "");
        if (bone.name.empty()) throw InputError(path, "joint " + std::to_string(bones.size()) + " has no name");
        bone.head = read_vec3(b.value("head", json()), path, "joint '" + bone.name + "' head");
        bone.tail = read_vec3(b.value("tail", json()), path, "joint '" + bone.name + "' tail");
        bone.deform = b.value("deform", true);
        const int parent = b.value("parent", -1);
        if (parent >= int(j["joints"].size()) || parent < -1)
            throw InputError(path, "joint '" + bone.name + "' has parent index " + std::to_string(parent) + " out of range");
        bones.push_back(bone);
    }
    return bones;
}

std::string weights_json(const std::vector<Bone>& bones, const SkinWeights& w, const std::vector<glm::vec3>& positions) {
    json names = json::array();
    for (const Bone& b : bones) names.push_back(b.name);
    json weights = json::array(), pos = json::array();
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        json list = json::array();
        for (int i = 0; i < w.slots; ++i)
            if (w.weights[v * w.slots + i] > 0.0f) list.push_back({w.bones[v * w.slots + i], float_json(w.weights[v * w.slots + i])});
        weights.push_back(list);
        if (v < positions.size()) pos.push_back(vec3_json(positions[v]));
    }
    return json({{"bones", names}, {"vertex_order", "original"}, {"weights", weights}, {"positions", pos}}).dump() + "\n";
}

void save_weights_file(const std::string& path, const std::vector<Bone>& bones, const SkinWeights& w,
                       const std::vector<glm::vec3>& positions) {
    write_file_atomic(path, weights_json(bones, w, positions));
}

std::vector<std::vector<std::pair<std::string, float>>> load_weights_by_name(const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.contains("bones") || !j.contains("weights")) throw InputError(path, "not a weights file (no \"bones\" and \"weights\")");
    const std::vector<std::string> names = j["bones"].get<std::vector<std::string>>();
    std::vector<std::vector<std::pair<std::string, float>>> out;
    for (const json& v : j["weights"]) {
        out.emplace_back();
        if (v.is_null()) continue;
        for (const json& pair : v) {
            const int b = pair[0].get<int>();
            if (b < 0 || b >= int(names.size())) throw InputError(path, "bone index " + std::to_string(b) + " out of range");
            out.back().emplace_back(names[b], pair[1].get<float>());
        }
    }
    return out;
}

std::vector<std::vector<std::pair<std::string, float>>> weights_by_name(const std::vector<Bone>& bones, const SkinWeights& w) {
    std::vector<std::vector<std::pair<std::string, float>>> out(w.vertex_count());
    for (size_t v = 0; v < w.vertex_count(); ++v)
        for (int i = 0; i < w.slots; ++i)
            if (w.weights[v * w.slots + i] > 0.0f) out[v].emplace_back(bones[w.bones[v * w.slots + i]].name, w.weights[v * w.slots + i]);
    return out;
}

double mean_l1_distance(const std::vector<std::vector<std::pair<std::string, float>>>& ours,
                        const std::vector<std::vector<std::pair<std::string, float>>>& reference) {
    // Fail closed: a short or empty reference would otherwise score as a perfect match.
    if (ours.size() != reference.size())
        throw std::invalid_argument("weights for " + std::to_string(ours.size()) + " vertices compared with a reference of " +
                                    std::to_string(reference.size()));
    double total = 0.0;
    size_t counted = 0;
    for (size_t v = 0; v < ours.size(); ++v) {
        if (reference[v].empty()) continue;
        std::map<std::string, double> diff;
        for (const auto& [name, w] : ours[v]) diff[name] += w;
        for (const auto& [name, w] : reference[v]) diff[name] -= w;
        double sum = 0.0;
        for (const auto& [name, d] : diff) sum += std::fabs(d);
        total += sum;
        ++counted;
    }
    if (counted == 0) throw std::invalid_argument("the reference weights no vertex: there is nothing to compare");
    return total / double(counted);
}

}  // namespace rs
