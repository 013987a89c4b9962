// Small pieces shared by the biped and quadruped fits: setting a widget with its mirror image,
// polylines by arc length, and carrying a whole sub-chain of the template with its end points.
#pragma once
#include "core/fit/fit_params.h"
#include "core/fit/fit_report.h"
#include "core/widgets/widget_set.h"

#include <string>
#include <vector>

namespace rs {

// The widgets being fitted and the report being filled. Setting a left widget sets its right
// partner to the exact mirror image; a centre widget is put on the mirror plane. Locked
// widgets are never moved.
struct FitTarget {
    WidgetSet& set;
    const WidgetSet placed;              // the template as placed on the bounds (read only)
    const std::vector<std::string>* locked = nullptr;
    FitReport& report;
    FitParams params;

    bool has(const std::string& name) const { return set.find(name) >= 0; }
    glm::vec3 at(const std::string& name) const;        // current position (0 if absent)
    glm::vec3 template_at(const std::string& name) const;  // as placed on the bounds
    void put(const std::string& name, glm::vec3 p, float confidence);
    bool is_locked(const std::string& name) const;
};

// The point at `fraction` (0..1) of the polyline's arc length.
glm::vec3 along_polyline(const std::vector<glm::vec3>& points, float fraction);
float polyline_length(const std::vector<glm::vec3>& points);

// A left polyline averaged with the mirror image of its right counterpart, point by point at
// equal arc-length fractions (as many points as the shorter has): one symmetric line.
std::vector<glm::vec3> symmetric_polyline(const std::vector<glm::vec3>& left, const std::vector<glm::vec3>& right);

// Arc-length fractions of each widget of `chain` along the template's chain (first 0, last 1).
std::vector<float> chain_fractions(const FitTarget& t, const std::vector<std::string>& chain);

// Places `chain` along `points` at the template's arc-length fractions.
void put_chain(FitTarget& t, const std::vector<std::string>& chain, const std::vector<glm::vec3>& points, float confidence);

// The similarity taking segment (p0, p1) onto (a, b), applied to x; x - p0 + a when either
// segment has zero length.
glm::vec3 map_similar(const glm::vec3& x, const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& a, const glm::vec3& b);

// A limb's middle widget (elbow, knee, stifle) on the other side of the line from `root` to
// `end` than in the template would bend the limb backwards: its offset from that line is turned
// to the template's side, keeping its length (at least `min_fraction` of the root-to-end
// distance). Returns whether it moved.
bool keep_bend(FitTarget& t, const std::string& root, const std::string& mid, const std::string& end, float min_fraction);

// Moves every widget under `root` (not root itself) by the similarity that takes the template
// segment (template_at(from), template_at(to)) onto (a, b): rotation, uniform scale, translation.
void carry_subtree(FitTarget& t, const std::string& root, const std::string& from, const std::string& to,
                   const glm::vec3& a, const glm::vec3& b, float confidence);

}  // namespace rs
