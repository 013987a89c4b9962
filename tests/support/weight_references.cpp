#include "support/weight_references.h"

#include "core/io/mesh_load.h"
#include "core/skin/heat_weights.h"
#include "core/skin/rigid_pieces.h"
#include "core/skin/weights_files.h"
#include "support/test_support.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <filesystem>
#include <stdexcept>

namespace rs::test {

// A child within this cosine of its joint's Y axis (26 degrees) is the bone's tail.
constexpr float kAlignedChild = 0.9f;

const std::vector<WeightReference>& weight_references() {
    static const std::vector<WeightReference> r = {
        {"CesiumMan", 0.239},         {"Quaternius_ModularMen_Casual", 0.238}, {"Quaternius_Wolf", 0.483},
        {"Quaternius_ShibaInu", 0.450}, {"Fox", 0.521},                        {"RiggedFigure", 0.670},
        {"Quaternius_Donkey", 0.499}, {"Quaternius_George", 0.623},            {"Quaternius_Husky", 0.341},
        {"Quaternius_Bull", 0.354},   {"Quaternius_Rat", 0.308},               {"Quaternius_Stegosaurus", 0.260},
        {"Quaternius_Trex", 0.260},   {"Quaternius_platformer_game_Character", 0.653}};
    return r;
}

std::vector<WeightCase> load_weight_cases() {
    std::vector<WeightCase> out;
    if (shared_asset("CesiumMan.glb").empty()) return out;
    for (const WeightReference& r : weight_references()) {
        WeightCase c;
        c.name = r.name, c.blender_l1 = r.blender_l1;
        c.mesh = load_mesh(shared_asset(c.name + ".glb"));
        c.bones = registered_skeleton(c.name);
        c.artist = load_weights_by_name(shared_asset(c.name + ".artist.json"));
        out.push_back(std::move(c));
    }
    return out;
}

std::vector<Bone> registered_skeleton(const std::string& name, glm::vec3* moved) {
    std::vector<Bone> bones = load_skeleton_bones(shared_asset(name + ".skel.json"));
    if (moved) *moved = glm::vec3(0.0f);
    const std::vector<Bone> skin = weight_case_bones(read_gltf_skin(shared_asset(name + ".glb")));
    glm::vec3 lo(1e30f), hi(-1e30f), first(0.0f);
    float spread = 0.0f;
    size_t matched = 0;
    for (const Bone& b : bones) {
        lo = glm::min(lo, b.head), hi = glm::max(hi, b.head);
        for (const Bone& s : skin) {
            if (s.name != b.name) continue;
            if (matched++ == 0) first = s.head - b.head;
            spread = std::max(spread, glm::length(s.head - b.head - first));
        }
    }
    // One offset for every head (within 1e-5 of the skeleton's size), and not nothing.
    const float size = glm::length(hi - lo), tol = 1e-5f * size;
    if (matched < bones.size() || spread > tol || glm::length(first) <= tol) return bones;
    for (Bone& b : bones) b.head += first, b.tail += first;
    if (moved) *moved = first;
    std::fprintf(stderr, "%s.skel.json lies (%.4f, %.4f, %.4f) off its mesh's bind pose: moved onto it\n", name.c_str(),
                 -first.x, -first.y, -first.z);
    return bones;
}

std::vector<Bone> weight_case_bones(const GltfSkin& skin) {
    const size_t n = skin.names.size();
    std::vector<Bone> bones(n);
    std::vector<glm::vec3> y_axis(n);
    for (size_t j = 0; j < n; ++j) {
        const glm::mat4 bind = skin.mesh_world * glm::inverse(skin.inverse_bind[j]);
        bones[j].name = skin.names[j], bones[j].parent = skin.parents[j], bones[j].head = glm::vec3(bind[3]);
        y_axis[j] = glm::normalize(glm::vec3(bind[1]));
        bones[j].deform = false;
    }
    for (size_t v = 0; v * size_t(skin.weights.slots) < skin.weights.bones.size(); ++v)
        for (int k = 0; k < skin.weights.slots; ++k)
            if (skin.weights.weights[v * size_t(skin.weights.slots) + size_t(k)] > 0.0f)
                bones[size_t(skin.weights.bones[v * size_t(skin.weights.slots) + size_t(k)])].deform = true;
    // Tails in parent order, since a leaf continues its parent's bone.
    std::vector<char> done(n, 0);
    const std::function<void(size_t)> aim = [&](size_t j) {
        if (done[j]) return;
        done[j] = 1;
        const int p = bones[j].parent;
        if (p >= 0) aim(size_t(p));
        // The child best aligned with the joint's Y axis when one lies near it (Blender and
        // Mixamo run a bone along Y), else with the way from its parent.
        std::vector<size_t> children;
        for (size_t c = 0; c < n; ++c)
            if (bones[c].parent == int(j) && glm::length(bones[c].head - bones[j].head) > 1e-6f) children.push_back(c);
        const auto best_along = [&](const glm::vec3& way, float& best) {
            size_t pick = n;
            for (size_t c : children) {
                const glm::vec3 to = glm::normalize(bones[c].head - bones[j].head);
                if (glm::dot(to, way) > best) best = glm::dot(to, way), pick = c;
            }
            return pick;
        };
        float on_y = kAlignedChild;
        size_t pick = children.size() == 1 ? children[0] : best_along(y_axis[j], on_y);
        if (pick == n && p >= 0 && glm::length(bones[j].head - bones[size_t(p)].head) > 1e-6f) {
            float any = -2.0f;
            pick = best_along(glm::normalize(bones[j].head - bones[size_t(p)].head), any);
        }
        if (pick < n) {
            bones[j].tail = bones[pick].head;
            return;
        }
        // A leaf, or no child ahead: its parent's bone again, or a short stub along Y for a root.
        bones[j].tail = bones[j].head + (p >= 0 ? bones[size_t(p)].tail - bones[size_t(p)].head : 0.05f * y_axis[j]);
    };
    for (size_t j = 0; j < n; ++j) aim(j);
    return bones;
}

WeightCase weight_case_from_gltf(const std::string& path) {
    WeightCase c;
    c.name = std::filesystem::path(path).stem().string();
    c.mesh = load_mesh(path);
    const GltfSkin skin = read_gltf_skin(path);
    c.bones = weight_case_bones(skin);
    if (skin.weights.bones.size() != c.mesh.vertex_count() * size_t(skin.weights.slots))
        throw std::runtime_error(path + ": the skin's weights do not match the mesh's vertices");
    c.artist = weights_by_name(c.bones, skin.weights);
    // Blender's bone heat has absolute tolerances: on a Mixamo file 2 cm tall (a 0.01 scale on
    // its armature) it weights almost nothing. Both sides are scaled to a diagonal of 2
    // (RigStudio's weights do not depend on the scale).
    const Bounds b = compute_bounds(c.mesh);
    if (!(glm::length(b.size()) > 0.0f)) throw std::runtime_error(path + ": the mesh has no extent");
    const float scale = 2.0f / glm::length(b.size());
    for (glm::vec3& p : c.mesh.positions) p = (p - b.min) * scale;
    for (Bone& bone : c.bones) bone.head = (bone.head - b.min) * scale, bone.tail = (bone.tail - b.min) * scale;
    return c;
}

double weight_score(const WeightCase& c, const WeightParams& params, WeightReport* report) {
    WeightOptions o;
    o.params = params;
    return mean_l1_distance(weights_by_name(c.bones, compute_skin_weights(c.mesh, c.bones, o, report)), c.artist);
}

std::vector<WeightParams> weight_grid() {
    std::vector<WeightParams> out;
    for (double heat : {3.0, 4.0, 5.0})
        for (float bias : {0.4f, 0.45f, 0.5f, 0.55f, 0.6f, 0.65f, 0.7f, 0.75f, 0.8f, 0.85f, 0.9f, 1.0f})
            for (float prune : {0.01f, 0.02f})
                for (bool stop : {false, true})
                    for (bool drop : {false, true})
                        for (Branches branch : {Branches::Off, Branches::Nearest})
                            for (float rigid : {0.0f, 0.9f, 0.8f, 0.7f}) {  // innermost: grid_scores reuses one solve
                                WeightParams p;
                                p.heat = heat, p.normal_bias = bias, p.prune = prune, p.leaf_stops_at_heads = stop,
                                p.drop_outside_parents = drop, p.branches = branch, p.rigid_share = rigid;
                                out.push_back(p);
                            }
    return out;
}

bool set_weight_param(WeightParams& p, const std::string& kv) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) return false;
    const std::string k = kv.substr(0, eq);
    const double v = std::atof(kv.c_str() + eq + 1);
    if (k == "heat") p.heat = v;
    else if (k == "bias") p.normal_bias = float(v);
    else if (k == "prune") p.prune = float(v);
    else if (k == "stop") p.leaf_stops_at_heads = v != 0.0;
    else if (k == "entry") p.outside_entry = float(v);
    else if (k == "drop") p.drop_outside_parents = v != 0.0;
    else if (k == "sym") p.symmetrize = v != 0.0;
    else if (k == "branch") p.branches = Branches(std::clamp(int(v), 0, 1));
    else if (k == "rigid") p.rigid_share = float(v);
    else return false;
    return true;
}

std::string describe(const WeightParams& p) {
    char s[200];
    std::snprintf(s, sizeof s,
                  "heat %.1f, bias %.2f, prune %.2f, leaves stop at heads %s, outside roots dropped %s, branches %s, rigid pieces %.2f",
                  p.heat, p.normal_bias, p.prune, p.leaf_stops_at_heads ? "on" : "off", p.drop_outside_parents ? "on" : "off",
                  p.branches == Branches::Off ? "off" : "to every child", p.rigid_share);
    return s;
}

std::vector<std::vector<double>> grid_scores(const std::vector<WeightParams>& grid, const std::vector<WeightCase>& cases) {
    std::vector<std::vector<double>> scores(grid.size());
    for (const WeightCase& c : cases) {
        std::string solved;  // the setting (without its rigid share) `base` was solved with
        SkinWeights base;
        WeightReport report;
        for (size_t s = 0; s < grid.size(); ++s) {
            WeightParams p = grid[s];
            p.rigid_share = 0.0f;
            if (describe(p) != solved) {
                WeightOptions o;
                o.params = p;
                report = {};
                base = compute_skin_weights(c.mesh, c.bones, o, &report);
                solved = describe(p);
            }
            SkinWeights w = base;
            make_pieces_rigid(w, report.piece_of_vertex, int(report.pieces.size()), grid[s].rigid_share);
            scores[s].push_back(mean_l1_distance(weights_by_name(c.bones, w), c.artist));
        }
    }
    return scores;
}

LeaveOneOut leave_one_out(const std::vector<std::vector<double>>& scores, const std::vector<WeightCase>& cases) {
    // The aim is to beat Blender on every character, so a setting is first judged by
    // how many of the characters it scores below Blender's figure, then by its mean ratio to
    // Blender's figures (the ratio, so a hard character does not outweigh an easy one).
    auto best_without = [&](size_t left_out) {
        size_t best = 0;
        int best_below = -1;
        double best_cost = 1e300;
        for (size_t s = 0; s < scores.size(); ++s) {
            double cost = 0.0;
            int below = 0;
            for (size_t c = 0; c < cases.size(); ++c)
                if (c != left_out) cost += scores[s][c] / cases[c].blender_l1, below += scores[s][c] < cases[c].blender_l1;
            if (below > best_below || (below == best_below && cost < best_cost)) best_below = below, best_cost = cost, best = s;
        }
        return best;
    };
    LeaveOneOut out;
    out.all_in = best_without(cases.size());
    for (size_t c = 0; c < cases.size(); ++c) {
        out.chosen.push_back(best_without(c));
        out.held_out.push_back(scores[out.chosen.back()][c]);
    }
    return out;
}

}  // namespace rs::test
