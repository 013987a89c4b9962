// Undo and redo of painted weights. Unlike the widgets and the pose, a weights snapshot is
// large (50,000 vertices x 4 slots), so a step stores only the vertices it changed, before and
// after: a stroke under a 5 cm brush is a few hundred vertices, however many dabs it took.
#pragma once
#include "core/mesh/vertex_weights.h"

#include <string>
#include <vector>

namespace rs {

struct WeightsStep {
    std::string what;                 // "Paint stroke", "Mirror weights L -> R", ...
    std::vector<uint32_t> vertices;   // the vertices changed
    std::vector<uint16_t> bones_before, bones_after;    // per vertex, `slots` each
    std::vector<float> weights_before, weights_after;
    bool empty() const { return vertices.empty(); }
};

// The step from `before` to `after` (same vertex count and slots): the vertices whose slots differ.
WeightsStep weights_step(const SkinWeights& before, const SkinWeights& after, std::string what);

class WeightsHistory {
public:
    void push(WeightsStep step);                  // no-op for an empty step; clears the redo list
    const WeightsStep* undo(SkinWeights& current);  // applies the last step's before; nullptr if none
    const WeightsStep* redo(SkinWeights& current);
    bool can_undo() const { return !undo_.empty(); }
    void clear() { undo_.clear(), redo_.clear(); }

private:
    std::vector<WeightsStep> undo_, redo_;
};

}  // namespace rs
