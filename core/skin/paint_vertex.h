// One vertex's weights while they are painted: a short list of (bone, weight), edited by a
// brush or a command, then settled back into the fixed slots so that the rules of every
// SkinWeights hold after each dab: no negative or NaN weight, a sum of 1, at most `slots`
// influences, and locked bones keeping exactly what they had.
#pragma once
#include "core/mesh/vertex_weights.h"

#include <cstdint>
#include <vector>

namespace rs {

struct Influences {
    static constexpr int kMax = 24;  // 8 slots, plus what a blur or a mirror brings in
    int count = 0;
    int bone[kMax];
    float weight[kMax];

    float of(int b) const;              // 0 when absent
    void set(int b, float w);           // adds the bone when absent (dropped when full)
    void add(int b, float w) { set(b, of(b) + w); }
};

// The vertex's non-zero influences.
Influences read_influences(const SkinWeights& weights, size_t vertex);

// Writes `next` into the vertex's slots, sorted by weight (largest first, ties by lower bone),
// unused slots bone 0 and weight 0. `next` must already be settled. Returns whether any slot
// changed.
bool write_influences(SkinWeights& weights, size_t vertex, const Influences& next);

// What a paint rule needs to know about the bones: which are locked (by bone index; shorter
// than the bone count means the rest are unlocked).
struct PaintLocks {
    std::vector<uint8_t> locked;
    bool is_locked(int bone) const { return bone >= 0 && size_t(bone) < locked.size() && locked[size_t(bone)]; }
};

// Settles `next` (the edited weights) against `before` (the vertex's weights before the edit):
//  1. NaN and negative weights become 0;
//  2. locked bones get their `before` weight back; they hold L in total, leaving 1 - L free;
//  3. the `kept` bones (the ones the brush set, at most 2: a joint and its mirror twin) keep
//     their new values, scaled down together if they exceed 1 - L;
//  4. the other unlocked bones are scaled to take up the rest. When none has weight, the kept
//     bones are scaled up to 1 - L instead (a joint that is the vertex's only unlocked influence
//     cannot lose weight: there is nowhere for it to go), and with no kept bone either, the
//     vertex keeps `before`;
//  5. an unkept weight below 1e-6 (round-off) goes to the largest unlocked bone;
//  6. beyond `slots` influences, the smallest unlocked, unkept ones are dropped and their weight
//     spread over the other unkept ones in proportion (or over the kept ones if none is left).
void settle_influences(Influences& next, const Influences& before, const PaintLocks& locks, const int* kept, int kept_count,
                       int slots);

}  // namespace rs
