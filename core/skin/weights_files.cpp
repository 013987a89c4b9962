#include "core/skin/weights_files.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/base/json_util.h"

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rs {

std::vector<Bone> load_skeleton_bones(const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.is_object() || !j.contains("joints") || !j["joints"].is_array() || j["joints"].empty())
        throw InputError(path, "not a skeleton file (no \"joints\" array)");
    std::vector<Bone> bones;
    const json& joints = j["joints"];
    for (const json& b : joints) {
        const JsonPlace place{path, "joint " + std::to_string(bones.size())};
        Bone bone;
        bone.name = json_string_or(b, "name", "", place);
        if (bone.name.empty()) throw InputError(path, "joint " + std::to_string(bones.size()) + " has no name");
        const JsonPlace named{path, "joint '" + bone.name + "'"};
        bone.head = read_vec3(json_member(b, "head", named), path, "joint '" + bone.name + "' head");
        bone.tail = read_vec3(json_member(b, "tail", named), path, "joint '" + bone.name + "' tail");
        bone.deform = json_bool_or(b, "deform", true, named);
        bone.parent = json_int_or(b, "parent", -1, -1, int(joints.size()) - 1, named);
        if (bone.parent >= int(bones.size()))
            throw InputError(path, "joint '" + bone.name + "' comes before its parent " + std::to_string(bone.parent));
        bones.push_back(bone);
    }
    return bones;
}

namespace {

// A float in its shortest round-trip form, as float_json writes it (with ".0" on whole numbers).
void append_float(std::string& out, float value) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, res.ptr);
    if (std::string_view(buf, size_t(res.ptr - buf)).find_first_of(".e") == std::string_view::npos) out += ".0";
}

}  // namespace

// Written directly rather than through a json tree: a 321,000-vertex mesh has over a million
// numbers, which as json values cost more than the weights themselves.
std::string weights_json(const std::vector<Bone>& bones, const SkinWeights& w, const std::vector<glm::vec3>& positions) {
    json names = json::array();
    for (const Bone& b : bones) names.push_back(b.name);
    std::string out = "{\"bones\":" + names.dump() + ",\"positions\":[";
    out.reserve(w.vertex_count() * (w.slots * 20 + 40));
    for (size_t v = 0; v < positions.size() && v < w.vertex_count(); ++v) {
        out += v ? ",[" : "[";
        for (int k = 0; k < 3; ++k) {
            if (k) out += ',';
            append_float(out, positions[v][k]);
        }
        out += ']';
    }
    out += "],\"vertex_order\":\"original\",\"weights\":[";
    for (size_t v = 0; v < w.vertex_count(); ++v) {
        out += v ? ",[" : "[";
        bool first = true;
        for (int i = 0; i < w.slots; ++i) {
            const float weight = w.weights[v * w.slots + i];
            if (!(weight > 0.0f)) continue;
            out += first ? "[" : ",[";
            out += std::to_string(w.bones[v * w.slots + i]);
            out += ',';
            append_float(out, weight);
            out += ']';
            first = false;
        }
        out += ']';
    }
    out += "]}\n";
    return out;
}

void save_weights_file(const std::string& path, const std::vector<Bone>& bones, const SkinWeights& w,
                       const std::vector<glm::vec3>& positions) {
    write_file_atomic(path, weights_json(bones, w, positions));
}

std::vector<std::vector<std::pair<std::string, float>>> load_weights_by_name(const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.is_object() || !j.contains("bones") || !j.contains("weights"))
        throw InputError(path, "not a weights file (no \"bones\" and \"weights\")");
    const JsonPlace top{path, ""};
    std::vector<std::string> names;
    for (const json& n : json_array_member(j, "bones", top)) names.push_back(json_as_string(n, {path, "bone " + std::to_string(names.size())}));
    std::vector<std::vector<std::pair<std::string, float>>> out;
    for (const json& v : json_array_member(j, "weights", top)) {
        const JsonPlace place{path, "vertex " + std::to_string(out.size())};
        out.emplace_back();
        if (v.is_null()) continue;
        if (!v.is_array()) place.fail("the weights must be an array of [bone, weight] pairs");
        for (const json& pair : v) {
            if (!pair.is_array() || pair.size() != 2) place.fail("each weight must be a [bone, weight] pair");
            const int b = json_as_int(pair[0], 0, int(names.size()) - 1, place.at("bone index"));
            out.back().emplace_back(names[b], json_as_float(pair[1], place.at("weight")));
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
