#include "core/skin/paint_commands.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

bool same_vertex(const SkinWeights& a, const SkinWeights& b, size_t v) {
    const size_t base = v * size_t(a.slots);
    return std::equal(a.weights.begin() + long(base), a.weights.begin() + long(base + size_t(a.slots)), b.weights.begin() + long(base)) &&
           std::equal(a.bones.begin() + long(base), a.bones.begin() + long(base + size_t(a.slots)), b.bones.begin() + long(base));
}

size_t count_changed(const SkinWeights& before, const SkinWeights& after) {
    size_t n = 0;
    for (size_t v = 0; v < after.vertex_count(); ++v) n += !same_vertex(before, after, v);
    return n;
}

// Writes one welded vertex's weights to all its original vertices.
void write_welded(SkinWeights& weights, const PaintSurface& surface, int w, const Influences& next) {
    for (int v : surface.originals_of(w)) write_influences(weights, size_t(v), next);
}

int twin(const std::vector<int>& bone_mirror, int b) {
    return b >= 0 && size_t(b) < bone_mirror.size() && bone_mirror[size_t(b)] >= 0 ? bone_mirror[size_t(b)] : b;
}

}  // namespace

size_t smooth_joint_weights(SkinWeights& weights, const PaintSurface& surface, int joint, int iterations, float strength,
                            const PaintLocks& locks) {
    if (joint < 0 || weights.vertex_count() != surface.welded_of.size()) return 0;
    const SkinWeights start = weights;
    std::vector<float> value(surface.size());
    for (int it = 0; it < iterations; ++it) {
        for (size_t w = 0; w < surface.size(); ++w) value[w] = read_influences(weights, size_t(surface.representative(int(w)))).of(joint);
        SkinWeights step = weights;
        for (size_t w = 0; w < surface.size(); ++w) {
            const auto nbs = surface.neighbours_of(int(w));
            if (nbs.empty()) continue;
            double mean = 0.0;
            for (int nb : nbs) mean += value[size_t(nb)];
            mean /= double(nbs.size());
            const float x = std::clamp(value[w] + float(mean - value[w]) * strength, 0.0f, 1.0f);
            if (x == value[w]) continue;
            const Influences before = read_influences(weights, size_t(surface.representative(int(w))));
            Influences next = before;
            next.set(joint, x);
            settle_influences(next, before, locks, &joint, 1, weights.slots);
            write_welded(step, surface, int(w), next);
        }
        weights = std::move(step);
    }
    return count_changed(start, weights);
}

size_t prune_weights_below(SkinWeights& weights, float threshold, const PaintLocks& locks) {
    size_t changed = 0;
    for (size_t v = 0; v < weights.vertex_count(); ++v) {
        const Influences before = read_influences(weights, v);
        Influences next = before;
        int largest = 0;
        for (int i = 1; i < next.count; ++i)
            if (next.weight[i] > next.weight[largest]) largest = i;
        bool dropped = false;
        for (int i = 0; i < next.count; ++i)
            if (i != largest && next.weight[i] < threshold && !locks.is_locked(next.bone[i])) next.weight[i] = 0.0f, dropped = true;
        if (!dropped) continue;
        settle_influences(next, before, locks, nullptr, 0, weights.slots);
        changed += write_influences(weights, v, next);
    }
    return changed;
}

size_t mirror_weights_side(SkinWeights& weights, const PaintSurface& surface, const std::vector<int>& bone_mirror,
                           bool from_positive, const PaintLocks& locks, size_t* unmatched) {
    if (weights.vertex_count() != surface.welded_of.size()) return 0;
    const SkinWeights start = weights;
    const float plane = 1e-6f * surface.diagonal;  // |x| below this: on the plane
    size_t lonely = 0;
    for (size_t w = 0; w < surface.size(); ++w) {
        const float x = surface.positions[w].x;
        const bool on_plane = std::fabs(x) <= plane;
        if (!on_plane && (x > 0.0f) == from_positive) continue;  // a source vertex
        const int m = surface.mirror[w];
        if (m < 0) {
            ++lonely;
            continue;
        }
        const Influences before = read_influences(start, size_t(surface.representative(int(w))));
        const Influences source = read_influences(start, size_t(surface.representative(m)));
        Influences next;
        for (int i = 0; i < source.count; ++i) next.add(twin(bone_mirror, source.bone[i]), source.weight[i]);
        if (on_plane) {  // its own image: the average of itself and its mirror
            for (int i = 0; i < next.count; ++i) next.weight[i] *= 0.5f;
            for (int i = 0; i < before.count; ++i) next.add(before.bone[i], 0.5f * before.weight[i]);
        }
        settle_influences(next, before, locks, nullptr, 0, weights.slots);
        write_welded(weights, surface, int(w), next);
    }
    if (unmatched) *unmatched = lonely;
    return count_changed(start, weights);
}

size_t blend_automatic_weights(SkinWeights& weights, const SkinWeights& automatic, const std::vector<int>& group, float blend,
                               const PaintLocks& locks) {
    if (weights.vertex_count() != automatic.vertex_count()) return 0;
    const float t = std::clamp(blend, 0.0f, 1.0f);
    size_t changed = 0;
    for (size_t v = 0; v < weights.vertex_count(); ++v) {
        const Influences painted = read_influences(weights, v), heat = read_influences(automatic, v);
        double painted_group = 0.0, heat_group = 0.0;
        for (int g : group) painted_group += painted.of(g), heat_group += heat.of(g);
        if (painted_group == 0.0 && heat_group == 0.0) continue;
        // Target: the group's automatic weights, the other joints' painted ones scaled to the rest.
        // (When the painted vertex has nothing outside the group, the rest is the automatic one's.)
        Influences next;
        const bool from_painted = painted_group < 1.0 - 1e-6;
        const Influences& others = from_painted ? painted : heat;
        const double rest = from_painted ? (1.0 - heat_group) / (1.0 - painted_group) : 1.0;
        for (int i = 0; i < others.count; ++i)
            if (std::find(group.begin(), group.end(), others.bone[i]) == group.end())
                next.add(others.bone[i], float(others.weight[i] * rest));
        for (int g : group)
            if (heat.of(g) > 0.0f) next.add(g, heat.of(g));
        // Then toward it by `blend`.
        for (int i = 0; i < next.count; ++i) next.weight[i] *= t;
        for (int i = 0; i < painted.count; ++i) next.add(painted.bone[i], (1.0f - t) * painted.weight[i]);
        settle_influences(next, painted, locks, nullptr, 0, weights.slots);
        changed += write_influences(weights, v, next);
    }
    return changed;
}

}  // namespace rs
