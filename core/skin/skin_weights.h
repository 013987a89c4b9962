// Automatic skin weights: bones in, per-vertex weights out (in the mesh's original vertex
// order). See core/skin/heat_weights.cpp for the method (bone heat diffusion, Baran and
// Popovic 2007) and how every hard case is handled.
#pragma once
#include "core/mesh/mesh.h"
#include "core/mesh/vertex_weights.h"
#include "core/skin/weight_params.h"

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
    int parent = -1;     // index in the bone list, -1 for a root (or unknown)
};

struct WeightOptions {
    int max_influences = 4;                      // 4 or 8
    int threads = 2;                             // right-hand sides solved in parallel
    std::function<void(float)> progress;         // 0..1, called from worker threads too
    const std::atomic<bool>* cancel = nullptr;   // set to stop early (throws WeightsCancelled)
    WeightParams params;                         // the chosen constants (weight_params.h)
};

struct WeightsCancelled : std::exception {
    const char* what() const noexcept override { return "weight computation cancelled"; }
};

// How one connected piece of the mesh was weighted, for the build report.
struct PieceReport {
    size_t vertices = 0;      // original vertices in the piece
    std::string method;       // "heat", "proximity", ...
    std::string reason;       // why a fallback was taken ("" for heat)
    std::string moves_with;   // the bone it was bound to wholly (WeightParams::rigid_share), or ""
};

// A bone whose segment is not where the flesh is, and what was done about it.
struct BoneTreatment {
    std::string bone;
    std::string treatment;
};

struct WeightReport {
    std::vector<PieceReport> pieces;
    std::vector<int> piece_of_vertex;          // per vertex, its entry in `pieces` (-1: in no triangle)
    std::vector<BoneTreatment> bones;          // bones treated before the heat (bone_distance.h)
    bool symmetric = false;                    // the weights were made mirror-symmetric
    std::map<std::string, double> timings_ms;  // per stage
};

}  // namespace rs
