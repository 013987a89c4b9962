// Automatic skin weights: bones in, per-vertex weights out (in the mesh's original vertex
// order). See core/skin/heat_weights.cpp for the method (bone heat diffusion, Baran and
// Popovic 2007) and how every hard case is handled.
#pragma once
#include "core/mesh/mesh.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rs {

// A bone as a segment from its joint (head) to its child joint (tail).
struct Bone {
    std::string name;
    glm::vec3 head{0.0f}, tail{0.0f};
    bool deform = true;  // only deform bones receive weights
};

// Weights with a fixed number of slots per vertex, sorted by weight (largest first); unused
// slots have bone 0 and weight 0. Every vertex's weights are >= 0 and sum to 1.
struct SkinWeights {
    int slots = 4;                  // influences per vertex: 4 (default) or 8
    std::vector<uint16_t> bones;    // vertex_count * slots, indices into the bone list
    std::vector<float> weights;     // vertex_count * slots
    size_t vertex_count() const { return slots ? weights.size() / size_t(slots) : 0; }
};

struct WeightOptions {
    int max_influences = 4;                      // 4 or 8
    int threads = 2;                             // right-hand sides solved in parallel
    std::function<void(float)> progress;         // 0..1, called from worker threads too
    const std::atomic<bool>* cancel = nullptr;   // set to stop early (throws WeightsCancelled)
};

struct WeightsCancelled : std::exception {
    const char* what() const noexcept override { return "weight computation cancelled"; }
};

// How one connected piece of the mesh was weighted, for the build report.
struct PieceReport {
    size_t vertices = 0;      // original vertices in the piece
    std::string method;       // "heat", "proximity", ...
    std::string reason;       // why a fallback was taken ("" for heat)
};

struct WeightReport {
    std::vector<PieceReport> pieces;
    std::map<std::string, double> timings_ms;  // per stage
};

// Never fails on a mesh load_mesh accepts: every vertex ends weighted. Throws
// std::invalid_argument when there is no deform bone, WeightsCancelled when cancelled.
SkinWeights compute_skin_weights(const Mesh& mesh, const std::vector<Bone>& bones, const WeightOptions& options = {},
                                 WeightReport* report = nullptr);

// Keeps the `slots` largest weights of a dense per-vertex list, renormalised (ties broken by
// the lower bone index, so symmetric inputs stay symmetric).
void prune_and_normalize(const std::vector<std::pair<int, float>>& dense, int slots, uint16_t* bones_out, float* weights_out);

}  // namespace rs
