// What a fit did: a confidence per widget and notes in words.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace rs {

struct FitReport {
    bool fitted = false;                      // false: the bounds placement was kept
    std::string kind;                         // the body read from the mesh ("biped", "quadruped", "")
    std::map<std::string, float> confidence;  // widget name -> 0..1 (absent: not fitted)
    std::vector<std::string> notes;           // fallbacks and skips, one line each
    std::vector<std::string> parts_added;     // widgets of the parts the fit added to the template (a biped's tail, ears)
};

// Confidence levels, by how a widget was placed.
constexpr float kConfidenceMeasured = 0.9f;   // at a section centre of its own limb
constexpr float kConfidenceDerived = 0.6f;    // from measured neighbours (proportions, a hand mapped on its arm)
constexpr float kConfidenceTemplate = 0.3f;   // the template's proportions only (the part was not found)
constexpr float kConfidenceOutside = 0.5f;    // factor when the widget ends outside the mesh

}  // namespace rs
