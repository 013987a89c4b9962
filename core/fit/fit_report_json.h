// The fit report as JSON, for `rigstudio build --report`: whether the mesh was fitted, the body
// read from it, the notes, and each widget's confidence (least sure first).
#pragma once
#include "core/base/json_util.h"
#include "core/fit/fit_report.h"

namespace rs {

// {"fitted": bool, "kind": "biped", "notes": [...], "confidence": [{"widget": .., "confidence": ..}, ...]}
json fit_report_json(const FitReport& report);

// The widgets sorted by confidence, least sure first (ties by name): what to check first.
std::vector<std::pair<std::string, float>> least_confident(const FitReport& report);

}  // namespace rs
