#include "core/project/painted_weights.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/skin/paint_vertex.h"
#include "core/skin/prune_weights.h"

#include <algorithm>
#include <map>

namespace rs {

namespace {

bool same_vertex(const SkinWeights& a, const SkinWeights& b, size_t v) {
    if (a.slots != b.slots) return false;
    const size_t base = v * size_t(a.slots);
    for (size_t s = base; s < base + size_t(a.slots); ++s)
        if (a.weights[s] != b.weights[s] || (a.weights[s] > 0.0f && a.bones[s] != b.bones[s])) return false;
    return true;
}

std::vector<std::pair<int, float>> vertex_list(const SkinWeights& w, size_t v) {
    std::vector<std::pair<int, float>> out;
    for (int s = 0; s < w.slots; ++s)
        if (w.weights[v * size_t(w.slots) + size_t(s)] > 0.0f)
            out.emplace_back(w.bones[v * size_t(w.slots) + size_t(s)], w.weights[v * size_t(w.slots) + size_t(s)]);
    return out;
}

json pairs_json(const std::vector<std::pair<int, float>>& list) {
    json out = json::array();
    for (auto [b, w] : list) out.push_back({b, float_json(w)});
    return out;
}

std::vector<std::pair<int, float>> pairs_from_json(const json& j, size_t bones, const JsonPlace& place) {
    std::vector<std::pair<int, float>> out;
    if (j.is_null()) return out;
    if (!j.is_array()) place.fail("the weights must be an array of [bone, weight] pairs");
    for (const json& pair : j) {
        if (!pair.is_array() || pair.size() != 2) place.fail("each weight must be a [bone, weight] pair");
        const int b = json_as_int(pair[0], 0, int(bones) - 1, place.at("bone index"));
        const float w = json_as_float(pair[1], place.at("weight"));
        if (w < 0.0f) place.fail("a weight is negative");
        out.emplace_back(b, w);
    }
    return out;
}

}  // namespace

PaintedWeights painted_weights_from(const std::vector<std::string>& joints, const SkinWeights& painted,
                                    const SkinWeights* automatic) {
    PaintedWeights whole{joints, painted.vertex_count(), true, {}, {}};
    for (size_t v = 0; v < painted.vertex_count(); ++v) whole.vertices.push_back(uint32_t(v)), whole.weights.push_back(vertex_list(painted, v));
    if (!automatic || automatic->vertex_count() != painted.vertex_count()) return whole;
    PaintedWeights diff{joints, painted.vertex_count(), false, {}, {}};
    for (size_t v = 0; v < painted.vertex_count(); ++v)
        if (!same_vertex(painted, *automatic, v)) diff.vertices.push_back(uint32_t(v)), diff.weights.push_back(whole.weights[v]);
    if (diff.vertices.size() * 2 < painted.vertex_count()) return diff;  // surely the smaller: skip measuring
    return painted_weights_json(diff).dump().size() < painted_weights_json(whole).dump().size() ? diff : whole;
}

json painted_weights_json(const PaintedWeights& p) {
    json out = {{"bones", p.bones}};
    json list = json::array();
    if (p.whole) {
        for (const auto& w : p.weights) list.push_back(pairs_json(w));
        out["vertex_order"] = "original";
        out["weights"] = std::move(list);
    } else {
        for (size_t i = 0; i < p.vertices.size(); ++i) list.push_back({p.vertices[i], pairs_json(p.weights[i])});
        out["vertex_count"] = p.vertex_count;
        out["vertices"] = std::move(list);
    }
    return out;
}

PaintedWeights painted_weights_from_json(const json& j, const std::string& file) {
    const JsonPlace top{file, "\"painted_weights\""};
    json_object(j, top);
    PaintedWeights p;
    for (const json& n : json_array_member(j, "bones", top)) p.bones.push_back(json_as_string(n, top.at("bone " + std::to_string(p.bones.size()))));
    if (j.contains("weights")) {
        p.whole = true;
        for (const json& v : json_array_member(j, "weights", top)) {
            p.weights.push_back(pairs_from_json(v, p.bones.size(), top.at("vertex " + std::to_string(p.vertices.size()))));
            p.vertices.push_back(uint32_t(p.vertices.size()));
        }
        p.vertex_count = p.vertices.size();
        return p;
    }
    p.vertex_count = size_t(json_as_int(json_member(j, "vertex_count", top), 0, 1 << 30, top.at("vertex_count")));
    for (const json& entry : json_array_member(j, "vertices", top)) {
        const JsonPlace place = top.at("entry " + std::to_string(p.vertices.size()));
        if (!entry.is_array() || entry.size() != 2) place.fail("each entry must be [vertex, [[bone, weight], ...]]");
        p.vertices.push_back(uint32_t(json_as_int(entry[0], 0, int(p.vertex_count) - 1, place.at("vertex"))));
        p.weights.push_back(pairs_from_json(entry[1], p.bones.size(), place));
    }
    return p;
}

PaintedWeights load_weights_file(const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.is_object() || !j.contains("bones") || !j.contains("weights"))
        throw InputError(path, "not a weights file (no \"bones\" and \"weights\")");
    if (j.contains("vertex_order") && j["vertex_order"] != "original")
        throw InputError(path, "\"vertex_order\" must be \"original\"");
    return painted_weights_from_json(j, path);
}

std::vector<std::string> unknown_painted_joints(const PaintedWeights& painted, const std::vector<std::string>& joints) {
    std::vector<bool> used(painted.bones.size(), false);
    for (const auto& list : painted.weights)
        for (auto [b, w] : list)
            if (w > 0.0f) used[size_t(b)] = true;
    std::vector<std::string> out;
    for (size_t b = 0; b < painted.bones.size(); ++b)
        if (used[b] && std::find(joints.begin(), joints.end(), painted.bones[b]) == joints.end()) out.push_back(painted.bones[b]);
    return out;
}

SkinWeights apply_painted_weights(const PaintedWeights& painted, const std::vector<std::string>& joints,
                                  const SkinWeights& automatic, std::vector<std::string>* notes) {
    SkinWeights out = automatic;
    auto note = [&](const std::string& s) {
        if (notes) notes->push_back(s);
    };
    if (painted.vertex_count != automatic.vertex_count()) {
        note("painted weights not kept: they were painted on " + std::to_string(painted.vertex_count) +
             " vertices and the mesh has " + std::to_string(automatic.vertex_count()));
        return out;
    }
    std::map<std::string, int> index;
    for (size_t j = 0; j < joints.size(); ++j) index.emplace(joints[j], int(j));
    std::vector<int> to_joint(painted.bones.size(), -1);
    for (size_t b = 0; b < painted.bones.size(); ++b)
        if (auto it = index.find(painted.bones[b]); it != index.end()) to_joint[b] = it->second;
    std::vector<std::pair<int, float>> dense;
    for (size_t i = 0; i < painted.vertices.size(); ++i) {
        dense.clear();
        for (auto [b, w] : painted.weights[i])
            if (to_joint[size_t(b)] >= 0) dense.emplace_back(to_joint[size_t(b)], w);
        const size_t v = painted.vertices[i];
        if (dense.empty()) continue;  // nothing of it left: the automatic weights stay
        if (dense.size() == painted.weights[i].size() && dense.size() <= size_t(out.slots)) {
            Influences exact;  // all kept and they fit: the painted values bit for bit
            for (auto [b, w] : dense) exact.add(b, w);
            write_influences(out, v, exact);
        } else {
            prune_and_normalize(dense, out.slots, &out.bones[v * size_t(out.slots)], &out.weights[v * size_t(out.slots)], 0.0f);
        }
    }
    const std::vector<std::string> lost = unknown_painted_joints(painted, joints);
    if (!lost.empty()) {
        std::string names;
        for (const std::string& n : lost) names += (names.empty() ? "" : ", ") + n;
        note("painted weights of " + std::to_string(lost.size()) + " joint(s) not kept (the rig has no joint of that name): " +
             names + "; their vertices' other painted weights were renormalised");
    }
    return out;
}

}  // namespace rs
