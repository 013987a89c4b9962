// Pick-walk table (see pick_walk.h for the rules).
#include "core/pose/pick_walk.h"

#include "core/rig/mirror_pose.h"

#include <tuple>

namespace rs {
namespace {

glm::vec3 rest_position(const Rig& rig, int c) { return glm::vec3(rig.nodes[rig.controls[c].node].rest[3]); }

float distance2(glm::vec3 a, glm::vec3 b) { return glm::dot(a - b, a - b); }

bool same_module(const Rig& rig, int a, int b) { return rig.controls[a].module == rig.controls[b].module; }

bool same_side(const Rig& rig, int a, int b) { return rig.controls[a].side == rig.controls[b].side; }

// Whether the chain goes on below k on its own side (the hips' children are the legs: the
// centre line ends there).
bool continues(const Rig& rig, int k, const std::vector<std::vector<int>>& children) {
    for (int g : children[k])
        if (same_side(rig, k, g)) return true;
    return false;
}

// The child that continues the chain (pick_walk.h, Down).
int down_of(const Rig& rig, int c, const std::vector<std::vector<int>>& children) {
    int best = c;
    std::tuple<int, float, int> best_key{8, 0.0f, 0};
    for (int k : children[c]) {
        const bool leaf = !continues(rig, k, children);
        const int rank = (same_side(rig, c, k) ? 0 : 4) + (same_module(rig, c, k) ? (leaf ? 2 : 0) : (leaf ? 3 : 1));
        const std::tuple<int, float, int> key{rank, distance2(rest_position(rig, c), rest_position(rig, k)), k};
        if (key < best_key) best_key = key, best = k;
    }
    return best;
}

// The ring that Left/Right cycle through, in build order (pick_walk.h, Left / Right).
std::vector<int> sibling_ring(const Rig& rig, int c, const std::vector<std::vector<int>>& children) {
    const int parent = rig.controls[c].pick_parent;
    if (parent < 0) return {c};
    const bool centre = rig.controls[c].side == Side::Center;
    std::vector<int> ring;
    for (int k : children[parent]) {
        const bool member = centre ? rig.controls[k].side == Side::Center
                                   : same_module(rig, c, k) && same_module(rig, c, parent) && rig.controls[k].kind == rig.controls[c].kind;
        if (member) ring.push_back(k);
    }
    return ring;
}

}  // namespace

PickWalkTable make_pick_walk_table(const Rig& rig) {
    const int n = int(rig.controls.size());
    std::vector<std::vector<int>> children(n);  // in build order
    for (int c = 0; c < n; ++c)
        if (rig.controls[c].pick_parent >= 0) children[rig.controls[c].pick_parent].push_back(c);
    const std::vector<int> partner = control_partners(rig);

    PickWalkTable table;
    table.next.resize(n);
    for (int c = 0; c < n; ++c) {
        std::array<int, 4>& next = table.next[c];
        const int parent = rig.controls[c].pick_parent;
        next[int(WalkDirection::Up)] = parent >= 0 ? parent : c;
        next[int(WalkDirection::Down)] = down_of(rig, c, children);
        const std::vector<int> ring = sibling_ring(rig, c, children);
        const bool sided = rig.controls[c].side != Side::Center;
        if (sided && ring.size() < 2) {
            next[int(WalkDirection::Left)] = next[int(WalkDirection::Right)] = partner[c];
            continue;
        }
        int at = 0;
        while (at < int(ring.size()) && ring[at] != c) ++at;
        const int size = int(ring.size());
        next[int(WalkDirection::Right)] = ring[(at + 1) % size];
        next[int(WalkDirection::Left)] = ring[(at + size - 1) % size];
    }
    return table;
}

int pick_walk(const PickWalkTable& table, int control, WalkDirection dir) {
    if (control < 0 || control >= int(table.next.size())) return -1;
    return table.next[control][int(dir)];
}

int pick_walk(const Rig& rig, int control, WalkDirection dir) { return pick_walk(make_pick_walk_table(rig), control, dir); }

}  // namespace rs
