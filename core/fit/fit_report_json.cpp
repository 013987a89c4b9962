#include "core/fit/fit_report_json.h"

#include <algorithm>

namespace rs {

std::vector<std::pair<std::string, float>> least_confident(const FitReport& report) {
    std::vector<std::pair<std::string, float>> out(report.confidence.begin(), report.confidence.end());
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return out;
}

json fit_report_json(const FitReport& report) {
    json j;
    j["fitted"] = report.fitted;
    j["kind"] = report.kind;
    j["notes"] = report.notes;
    j["confidence"] = json::array();
    for (const auto& [name, c] : least_confident(report)) j["confidence"].push_back({{"widget", name}, {"confidence", float_json(c)}});
    return j;
}

}  // namespace rs
