#include "core/fit/pull_inside.h"

#include "core/fit/track_limb.h"

#include <limits>
#include <vector>

namespace rs {

namespace {

// The first point inside the skin at 5% steps along [a, b] from a, whose x is at least `min_x`.
bool first_inside(const InsideMesh& inside, const glm::vec3& a, const glm::vec3& b, float min_x, glm::vec3& out) {
    for (int k = 1; k <= 19; ++k) {
        const glm::vec3 q = a + (float(k) / 20.0f) * (b - a);
        if (q.x >= min_x && inside.inside(q)) return out = q, true;
    }
    return false;
}

// The middle of the first stretch of skin on the way from a towards b whose x stays at least
// `min_x`: where a left joint outside the body's side lands when the section's centre is across
// the mirror plane. Found at 5% steps, its ends refined by bisection so that it moves
// continuously with the mesh (an .fbx and a .glb of one character agree).
bool middle_of_first_inside(const InsideMesh& inside, const glm::vec3& a, const glm::vec3& b, float min_x, glm::vec3& out) {
    const auto in = [&](float f) {
        const glm::vec3 q = a + f * (b - a);
        return q.x >= min_x && inside.inside(q);
    };
    // The boundary between fraction `out_f` (outside) and `in_f` (inside).
    const auto edge = [&](float out_f, float in_f) {
        for (int i = 0; i < 16; ++i) {
            const float m = 0.5f * (out_f + in_f);
            (in(m) ? in_f : out_f) = m;
        }
        return in_f;
    };
    int first = -1, last = -1;
    for (int k = 1; k <= 20; ++k) {
        if (in(float(k) / 20.0f)) {
            if (first < 0) first = k;
            last = k;
        } else if (first >= 0) {
            break;
        }
    }
    if (first < 0) return false;
    const float enter = edge(float(first - 1) / 20.0f, float(first) / 20.0f);
    const float leave = last == 20 ? 1.0f : edge(float(last + 1) / 20.0f, float(last) / 20.0f);
    out = a + 0.5f * (enter + leave) * (b - a);
    return true;
}

// A widget no joint hangs from (foot pivots aside): a chain's end, which only aims its parent.
bool is_chain_end(const WidgetSet& set, const Widget& w) {
    for (const Widget& other : set.widgets)
        if (other.def.parent == w.def.name && !other.def.pivot_only) return false;
    return true;
}

}  // namespace

int pull_inside(FitTarget& t, const MeshSlicer& s, const InsideMesh& inside, float tolerance, float link) {
    int moved = 0;
    for (size_t i = 0; i < t.set.size(); ++i) {
        const Widget& w = t.set.widgets[i];
        if (w.def.pivot_only || w.def.side == Side::Right || t.is_locked(w.def.name)) continue;
        if (!t.report.confidence.count(w.def.name)) continue;
        const glm::vec3 p = w.position;
        if (!inside.outside_by_more_than(p, tolerance)) continue;
        // A centre on the parent would make a zero-length bone: keep at least half the
        // template's bone length from it.
        const int parent = t.set.find(w.def.parent);
        // The root is the placement control's, on the ground between the feet, outside the
        // skin by nature: pulled in, it went to whichever section centre was nearest, which
        // the mesh's last digits decided (12 to 24% of the diagonal apart on seven of the nine
        // quadrupeds with their vertices moved 0.05% of the diagonal at random), with the
        // placement control floating inside the body.
        if (parent < 0) continue;
        const bool end = parent >= 0 && is_chain_end(t.set, w);
        const glm::vec3 from = parent >= 0 ? t.set.widgets[parent].position : p;
        const float min_len = parent >= 0 ? 0.5f * glm::length(t.template_at(w.def.name) - t.template_at(w.def.parent)) : 0.0f;
        // A left widget keeps to its side: the body's centre would put it on its mirror image,
        // a left and right pair on one spot (an ear tip outside a thin ear pulled into the
        // skull, a scapula outside a narrow chest). No widget jumps further than pull_reach times
        // its bone's length (an ear outside a small head into the middle of a long body).
        const float min_x = w.def.side == Side::Left ? t.params.pull_keep_side * p.x : -std::numeric_limits<float>::max();
        const float bone = parent >= 0 ? glm::length(p - from) : std::numeric_limits<float>::max();
        const float reach = t.params.pull_reach * bone;
        // The centres of the section pieces through p within `reach` that are inside and keep
        // min_len from the parent, each with its distance and how far the piece's own centre
        // is; an end widget only aims its parent's bone, so it may not turn that bone back on
        // itself (a tail tip off the end pulled to the middle of a horizontal section, in front
        // of the joints before it).
        struct Centre {
            glm::vec3 at;
            float d, jump;
        };
        std::vector<Centre> centres;
        for (int axis = 0; axis < 3; ++axis)
            for (const SliceCluster& c : s.slice(axis, p[axis], link)) {
                glm::vec3 centre = c.centre;
                centre[axis] = p[axis];
                if (w.def.side == Side::Center) centre.x = 0.0f;
                const float jump = glm::length(centre - p);
                if (jump > reach) continue;
                if (centre.x < min_x && !middle_of_first_inside(inside, p, centre, min_x, centre)) continue;
                const bool keeps_way = !end || glm::dot(centre - from, p - from) > 0.0f;
                if (keeps_way && glm::length(centre - from) >= min_len && inside.inside(centre))
                    centres.push_back({centre, distance_to_section(c, p, axis) + glm::length(centre - p), jump});
            }
        // The nearest of them within `within` of the widget.
        const auto nearest_centre = [&](float within, glm::vec3& out) {
            float best_d = std::numeric_limits<float>::max();
            for (const Centre& c : centres)
                if (c.jump <= within && c.d < best_d) out = c.at, best_d = c.d;
            return best_d < std::numeric_limits<float>::max();
        };
        // A joint with children moves to a centre within pull_reach bones, else back along its
        // bone to the first point inside. A chain's end sets only its parent's bone, so it tries
        // a centre within one bone's length first, then back along the bone, and only then
        // further (a jaw's end under a human chin went to the centre of the body's side profile,
        // in the chest, and the jaw bone heated the breasts).
        glm::vec3 best(0.0f);
        const auto back_along_bone = [&] { return parent >= 0 && first_inside(inside, p, from, min_x, best); };
        const bool found = end ? nearest_centre(bone, best) || back_along_bone() || nearest_centre(reach, best)
                               : nearest_centre(reach, best) || back_along_bone();
        if (!found) continue;
        const float c = t.report.confidence[w.def.name];
        t.put(w.def.name, best, c * kConfidenceOutside);
        ++moved;
    }
    if (moved) t.report.notes.push_back(std::to_string(moved) + " widget(s) outside the skin moved to the centre of the nearest section");
    return moved;
}

}  // namespace rs
