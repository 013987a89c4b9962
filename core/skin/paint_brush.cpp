#include "core/skin/paint_brush.h"

#include <algorithm>
#include <cmath>

namespace rs {

float brush_falloff(Falloff falloff, float t) {
    if (!(t < 1.0f)) return 0.0f;
    t = std::max(t, 0.0f);
    switch (falloff) {
        case Falloff::Linear: return 1.0f - t;
        case Falloff::Constant: return 1.0f;
        case Falloff::Smooth: break;
    }
    return 1.0f - t * t * (3.0f - 2.0f * t);
}

void WeightPainter::gather(const Brush& brush, const Dab& dab, const glm::vec3& centre, bool test_facing,
                           std::vector<float>& falloff) {
    const float r2 = brush.radius * brush.radius;
    const bool facing = test_facing && dab.view && dab.normals && !dab.normals->empty();
    for (size_t w = 0; w < surface_.size(); ++w) {
        const glm::vec3 d = surface_.positions[w] - centre;
        const float d2 = glm::dot(d, d);
        if (d2 >= r2) continue;
        if (facing) {
            const size_t rep = size_t(surface_.representative(int(w)));
            if (rep < dab.normals->size() && glm::dot((*dab.normals)[rep], *dab.view) >= 0.0f) continue;
        }
        const float f = brush_falloff(brush.falloff, std::sqrt(d2) / brush.radius);
        if (f <= 0.0f) continue;
        if (falloff_[w] == 0.0f && mirror_falloff_[w] == 0.0f) hit_.push_back(int(w));
        falloff[w] = f;
    }
}

float WeightPainter::neighbour_mean(const SkinWeights& weights, int welded, int joint) const {
    const auto nbs = surface_.neighbours_of(welded);
    if (nbs.empty()) return read_influences(weights, size_t(surface_.representative(welded))).of(joint);
    double sum = 0.0;
    for (int nb : nbs) sum += read_influences(weights, size_t(surface_.representative(nb))).of(joint);
    return float(sum / double(nbs.size()));
}

Influences WeightPainter::target(const SkinWeights& weights, const Brush& brush, int welded, int joint, float f,
                                 int mirror_joint, float mirror_f) const {
    const Influences before = read_influences(weights, size_t(surface_.representative(welded)));
    Influences next = before;
    const float s = std::clamp(brush.strength, 0.0f, 1.0f);
    if (brush.tool == BrushTool::Blur) {  // every joint toward the neighbours' mean vector
        const float g = s * std::max(f, mirror_f);
        const auto nbs = surface_.neighbours_of(welded);
        if (nbs.empty()) return before;
        Influences mean;
        for (int nb : nbs) {
            const Influences n = read_influences(weights, size_t(surface_.representative(nb)));
            for (int i = 0; i < n.count; ++i) mean.add(n.bone[i], n.weight[i] / float(nbs.size()));
        }
        for (int i = 0; i < next.count; ++i) next.weight[i] *= 1.0f - g;
        for (int i = 0; i < mean.count; ++i) next.add(mean.bone[i], g * mean.weight[i]);
        return next;
    }
    auto painted = [&](int b, float g) {
        const float w = before.of(b);
        float x = w;
        switch (brush.tool) {
            case BrushTool::Add: x = w + s * g; break;
            case BrushTool::Subtract: x = w - s * g; break;
            case BrushTool::Replace: x = w + (std::clamp(brush.value, 0.0f, 1.0f) - w) * s * g; break;
            case BrushTool::Smooth: x = w + (neighbour_mean(weights, welded, b) - w) * s * g; break;
            case BrushTool::Blur: break;
        }
        return std::clamp(x, 0.0f, 1.0f);
    };
    if (mirror_joint == joint) {
        next.set(joint, painted(joint, std::max(f, mirror_f)));
    } else {
        // Both values from `before`, so a vertex under both dabs is painted symmetrically.
        const float a = f > 0.0f ? painted(joint, f) : before.of(joint);
        const float b = mirror_f > 0.0f ? painted(mirror_joint, mirror_f) : before.of(mirror_joint);
        next.set(joint, a);
        next.set(mirror_joint, b);
    }
    return next;  // settled by the caller, which has the locks
}

const std::vector<int>& WeightPainter::dab(SkinWeights& weights, const Brush& brush, const Dab& dab, const PaintLocks& locks,
                                           const std::vector<int>& bone_mirror) {
    changed_.clear();
    hit_.clear();
    targets_.clear();
    if (weights.vertex_count() != surface_.welded_of.size() || !(brush.radius > 0.0f)) return changed_;
    if (brush.tool != BrushTool::Blur && dab.joint < 0) return changed_;
    falloff_.resize(surface_.size(), 0.0f);
    mirror_falloff_.resize(surface_.size(), 0.0f);
    gather(brush, dab, dab.centre, true, falloff_);
    int mirror_joint = dab.joint;
    if (brush.x_mirror) {
        if (dab.joint >= 0 && size_t(dab.joint) < bone_mirror.size() && bone_mirror[size_t(dab.joint)] >= 0)
            mirror_joint = bone_mirror[size_t(dab.joint)];
        gather(brush, dab, glm::vec3(-dab.centre.x, dab.centre.y, dab.centre.z), false, mirror_falloff_);
    }
    // Every target from the weights before the dab (a Jacobi step: the order of vertices does
    // not matter, and smoothing reads unpainted neighbours).
    for (int w : hit_) {
        const Influences before = read_influences(weights, size_t(surface_.representative(w)));
        Influences next = target(weights, brush, w, dab.joint, falloff_[size_t(w)], mirror_joint, mirror_falloff_[size_t(w)]);
        int kept[2], n = 0;
        if (brush.tool != BrushTool::Blur) {
            if (falloff_[size_t(w)] > 0.0f || mirror_joint == dab.joint) kept[n++] = dab.joint;
            if (mirror_joint != dab.joint && mirror_falloff_[size_t(w)] > 0.0f) kept[n++] = mirror_joint;
        }
        settle_influences(next, before, locks, kept, n, weights.slots);
        targets_.push_back({w, next});
    }
    for (const Target& t : targets_)
        for (int v : surface_.originals_of(t.welded))
            if (write_influences(weights, size_t(v), t.next)) changed_.push_back(v);
    for (int w : hit_) falloff_[size_t(w)] = 0.0f, mirror_falloff_[size_t(w)] = 0.0f;
    return changed_;
}

}  // namespace rs
