#include "core/document/weights_history.h"

#include <algorithm>

namespace rs {

WeightsStep weights_step(const SkinWeights& before, const SkinWeights& after, std::string what) {
    WeightsStep step;
    step.what = std::move(what);
    if (before.slots != after.slots || before.vertex_count() != after.vertex_count()) return step;
    const size_t slots = size_t(after.slots);
    for (size_t v = 0; v < after.vertex_count(); ++v) {
        const size_t a = v * slots, b = a + slots;
        if (std::equal(before.weights.begin() + long(a), before.weights.begin() + long(b), after.weights.begin() + long(a)) &&
            std::equal(before.bones.begin() + long(a), before.bones.begin() + long(b), after.bones.begin() + long(a)))
            continue;
        step.vertices.push_back(uint32_t(v));
        step.bones_before.insert(step.bones_before.end(), before.bones.begin() + long(a), before.bones.begin() + long(b));
        step.bones_after.insert(step.bones_after.end(), after.bones.begin() + long(a), after.bones.begin() + long(b));
        step.weights_before.insert(step.weights_before.end(), before.weights.begin() + long(a), before.weights.begin() + long(b));
        step.weights_after.insert(step.weights_after.end(), after.weights.begin() + long(a), after.weights.begin() + long(b));
    }
    return step;
}

namespace {

void apply(const WeightsStep& step, bool after, SkinWeights& w) {
    const size_t slots = size_t(w.slots);
    const auto& bones = after ? step.bones_after : step.bones_before;
    const auto& weights = after ? step.weights_after : step.weights_before;
    for (size_t i = 0; i < step.vertices.size(); ++i) {
        if (size_t(step.vertices[i]) >= w.vertex_count()) continue;  // a step made for another mesh: never applied
        std::copy_n(bones.begin() + long(i * slots), slots, w.bones.begin() + long(size_t(step.vertices[i]) * slots));
        std::copy_n(weights.begin() + long(i * slots), slots, w.weights.begin() + long(size_t(step.vertices[i]) * slots));
    }
}

}  // namespace

void WeightsHistory::push(WeightsStep step) {
    if (step.empty()) return;
    undo_.push_back(std::move(step));
    redo_.clear();
}

const WeightsStep* WeightsHistory::undo(SkinWeights& current) {
    if (undo_.empty()) return nullptr;
    apply(undo_.back(), false, current);
    redo_.push_back(std::move(undo_.back()));
    undo_.pop_back();
    return &redo_.back();
}

const WeightsStep* WeightsHistory::redo(SkinWeights& current) {
    if (redo_.empty()) return nullptr;
    apply(redo_.back(), true, current);
    undo_.push_back(std::move(redo_.back()));
    redo_.pop_back();
    return &undo_.back();
}

}  // namespace rs
