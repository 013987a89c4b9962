#include "core/fit/pull_inside.h"

#include "core/fit/track_limb.h"

#include <limits>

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
        const glm::vec3 from = parent >= 0 ? t.set.widgets[parent].position : p;
        const float min_len = parent >= 0 ? 0.5f * glm::length(t.template_at(w.def.name) - t.template_at(w.def.parent)) : 0.0f;
        glm::vec3 best(0.0f);
        float best_d = std::numeric_limits<float>::max();
        for (int axis = 0; axis < 3; ++axis)
            for (const SliceCluster& c : s.slice(axis, p[axis], link)) {
                glm::vec3 centre = c.centre;
                centre[axis] = p[axis];
                if (w.def.side == Side::Center) centre.x = 0.0f;
                const float d = distance_to_section(c, p, axis) + glm::length(centre - p);
                if (d < best_d && glm::length(centre - from) >= min_len && inside.inside(centre)) best = centre, best_d = d;
            }
        if (best_d == std::numeric_limits<float>::max()) continue;
        // A side widget keeps to its side: the body's centre would put it on its mirror image,
        // a left and right pair on one spot (an ear tip outside a thin ear pulled into the
        // skull, a scapula outside a narrow chest). It comes back along its bone instead (to the
        // first point inside), or else stops at the first point inside on the way to that
        // centre, on its side; only with neither does it take the centre.
        if (w.def.side == Side::Left && best.x < 0.5f * p.x) {
            glm::vec3 q;
            if (first_inside(inside, p, from, 0.5f * p.x, q) || first_inside(inside, p, best, 0.5f * p.x, q)) best = q;
        }
        const float c = t.report.confidence[w.def.name];
        t.put(w.def.name, best, c * kConfidenceOutside);
        ++moved;
    }
    if (moved) t.report.notes.push_back(std::to_string(moved) + " widget(s) outside the skin moved to the centre of the nearest section");
    return moved;
}

}  // namespace rs
