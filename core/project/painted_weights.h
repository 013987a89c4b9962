// Painted skin weights as a project keeps them: by joint name, so they survive a rebuild of
// the rig (same joints: every value kept; renamed or removed joints: the rest kept, with a
// note naming what was lost), and compactly: only the vertices that differ from the automatic
// weights, or the whole set, whichever is the smaller text.
//
// In the .rig.json, "painted_weights" is either the whole set, in the layout of a weights file
// (`rigstudio weights --out`, ../shared/assets/NAME.artist.json):
//   {"bones": [names], "vertex_order": "original", "weights": [per vertex [[bone, weight], ...]]}
// or the differences from the automatic weights:
//   {"bones": [names], "vertex_count": N, "vertices": [[vertex, [[bone, weight], ...]], ...]}
#pragma once
#include "core/base/json_util.h"
#include "core/mesh/vertex_weights.h"

#include <string>
#include <utility>
#include <vector>

namespace rs {

struct PaintedWeights {
    std::vector<std::string> bones;  // joint names, indexed by the pairs below
    size_t vertex_count = 0;         // of the mesh they were painted on
    bool whole = false;              // every vertex listed, in order (else only `vertices`)
    std::vector<uint32_t> vertices;  // the vertices listed (0..vertex_count-1 when whole)
    std::vector<std::vector<std::pair<int, float>>> weights;  // per listed vertex, (bone, weight)
};

// The painted weights against the automatic ones (nullptr: the whole set). `joints` names the
// bones of both (bone index = joint index).
PaintedWeights painted_weights_from(const std::vector<std::string>& joints, const SkinWeights& painted,
                                    const SkinWeights* automatic);

json painted_weights_json(const PaintedWeights& painted);
// Throws InputError(file, ...) naming the field: not an object, bad indices, NaN weights.
PaintedWeights painted_weights_from_json(const json& j, const std::string& file);

// A weights file (`rigstudio weights --out`, NAME.artist.json) as a whole painted set.
PaintedWeights load_weights_file(const std::string& path);

// The automatic weights with the painted ones written over them, bones matched by name to
// `joints`. A painted vertex is pruned to the automatic weights' slots and renormalised. What
// could not be kept goes to `notes` as one line each: painted joints this rig lacks (named),
// or every painted vertex when the mesh's vertex count differs.
SkinWeights apply_painted_weights(const PaintedWeights& painted, const std::vector<std::string>& joints,
                                  const SkinWeights& automatic, std::vector<std::string>* notes);

// The joints `painted` names that are not in `joints` (for a strict command-line check).
std::vector<std::string> unknown_painted_joints(const PaintedWeights& painted, const std::vector<std::string>& joints);

}  // namespace rs
