#include "core/skin/paint_vertex.h"

#include <algorithm>
#include <cmath>

namespace rs {

float Influences::of(int b) const {
    for (int i = 0; i < count; ++i)
        if (bone[i] == b) return weight[i];
    return 0.0f;
}

void Influences::set(int b, float w) {
    for (int i = 0; i < count; ++i)
        if (bone[i] == b) {
            weight[i] = w;
            return;
        }
    if (count < kMax) bone[count] = b, weight[count++] = w;
}

Influences read_influences(const SkinWeights& weights, size_t vertex) {
    Influences out;
    const size_t base = vertex * size_t(weights.slots);
    for (int s = 0; s < weights.slots; ++s)
        if (weights.weights[base + s] > 0.0f) out.add(weights.bones[base + s], weights.weights[base + s]);
    return out;
}

bool write_influences(SkinWeights& weights, size_t vertex, const Influences& next) {
    int order[Influences::kMax];
    int n = 0;
    for (int i = 0; i < next.count; ++i)
        if (next.weight[i] > 0.0f) order[n++] = i;
    std::sort(order, order + n, [&](int a, int b) {
        return next.weight[a] != next.weight[b] ? next.weight[a] > next.weight[b] : next.bone[a] < next.bone[b];
    });
    const size_t base = vertex * size_t(weights.slots);
    bool changed = false;
    for (int s = 0; s < weights.slots; ++s) {
        const bool used = s < n;
        const uint16_t b = used ? uint16_t(next.bone[order[s]]) : 0;
        const float w = used ? next.weight[order[s]] : 0.0f;
        changed |= weights.bones[base + s] != b || weights.weights[base + s] != w;
        weights.bones[base + s] = b;
        weights.weights[base + s] = w;
    }
    return changed;
}

namespace {

constexpr float kNoise = 1e-6f;  // weights below this are round-off

bool in(const int* list, int n, int b) { return std::find(list, list + n, b) != list + n; }

// Scales the entries `pick` accepts so that they sum to `target` (no-op when they sum to 0).
template <class Pick>
double scale_to(Influences& v, double target, Pick pick) {
    double sum = 0.0;
    for (int i = 0; i < v.count; ++i)
        if (pick(i)) sum += v.weight[i];
    if (sum <= 0.0) return 0.0;
    const double k = target / sum;
    for (int i = 0; i < v.count; ++i)
        if (pick(i)) v.weight[i] = float(v.weight[i] * k);
    return sum;
}

void remove_zeros(Influences& v) {
    int k = 0;
    for (int i = 0; i < v.count; ++i)
        if (v.weight[i] > 0.0f) v.bone[k] = v.bone[i], v.weight[k++] = v.weight[i];
    v.count = k;
}

}  // namespace

void settle_influences(Influences& next, const Influences& before, const PaintLocks& locks, const int* kept, int kept_count,
                       int slots) {
    for (int i = 0; i < next.count; ++i)
        if (!std::isfinite(next.weight[i]) || next.weight[i] < 0.0f || locks.is_locked(next.bone[i])) next.weight[i] = 0.0f;
    double locked = 0.0;
    for (int i = 0; i < before.count; ++i)
        if (locks.is_locked(before.bone[i])) next.set(before.bone[i], before.weight[i]), locked += before.weight[i];
    const double free = std::max(0.0, 1.0 - locked);
    auto is_kept = [&](int i) { return !locks.is_locked(next.bone[i]) && in(kept, kept_count, next.bone[i]); };
    auto is_other = [&](int i) { return !locks.is_locked(next.bone[i]) && !in(kept, kept_count, next.bone[i]); };
    double kept_sum = 0.0;
    for (int i = 0; i < next.count; ++i)
        if (is_kept(i)) kept_sum += next.weight[i];
    if (kept_sum > free) scale_to(next, free, is_kept), kept_sum = free;
    if (scale_to(next, free - kept_sum, is_other) <= 0.0 && free - kept_sum > 0.0) {
        if (kept_sum > 0.0) scale_to(next, free, is_kept);
        else if (free > 0.0) {  // nothing unlocked has weight: keep the vertex as it was
            next = before;
            return;
        }
    }
    // Round-off (1 - 0.9999999 left to the others) is no influence: it goes to the largest
    // unlocked bone.
    int largest = -1;
    for (int i = 0; i < next.count; ++i)
        if (!locks.is_locked(next.bone[i]) && (largest < 0 || next.weight[i] > next.weight[largest])) largest = i;
    for (int i = 0; i < next.count; ++i)
        if (i != largest && is_other(i) && next.weight[i] > 0.0f && next.weight[i] < kNoise)
            next.weight[largest] += next.weight[i], next.weight[i] = 0.0f;
    remove_zeros(next);
    // At most `slots` influences: drop the smallest unlocked, unkept ones.
    while (next.count > slots) {
        int smallest = -1;
        for (int i = 0; i < next.count; ++i)
            if (is_other(i) && (smallest < 0 || next.weight[i] < next.weight[smallest])) smallest = i;
        if (smallest < 0) break;  // only locked and kept bones left (more than the slots: not reachable with 8)
        const float dropped = next.weight[smallest];
        next.weight[smallest] = 0.0f;
        remove_zeros(next);
        double others = 0.0;
        for (int i = 0; i < next.count; ++i)
            if (is_other(i)) others += next.weight[i];
        if (others > 0.0) scale_to(next, others + dropped, is_other);
        else scale_to(next, kept_sum + dropped, is_kept), kept_sum += dropped;
    }
}

}  // namespace rs
