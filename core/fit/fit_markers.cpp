// Markers as constraints. Each marker, parents first, turns the chain from its anchor to its
// widget about the anchor (the similarity S: x -> a + s R (x - a), taking the widget onto the
// marker), and S carries everything hanging from that chain, so a moved wrist turns the hand
// with the forearm and a moved chin bends the neck and carries the head. Markers further down
// are applied after and pull their own widgets back onto themselves, which is what makes every
// marker a constraint: a raised groin carries the spine and the leg roots, the knees stay on
// their markers and the thighs follow between the two.
#include "core/fit/fit_markers.h"

#include "core/fit/fit_tools.h"
#include "core/geom/ray.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

struct MarkerSpec {
    const char* label;
    const char* widget;
};

const std::vector<MarkerSpec>& biped_markers() {
    static const std::vector<MarkerSpec> specs{
        {"chin", "C_jawEnd_wdg"},        {"groin", "C_hips_wdg"},          {"left elbow", "L_elbow_wdg"},
        {"right elbow", "R_elbow_wdg"},  {"left wrist", "L_wrist_wdg"},    {"right wrist", "R_wrist_wdg"},
        {"left knee", "L_knee_wdg"},     {"right knee", "R_knee_wdg"},     {"tail root", "C_tail1_wdg"}};
    return specs;
}

const std::vector<MarkerSpec>& quadruped_markers() {
    static const std::vector<MarkerSpec> specs{
        {"chin", "C_jawEnd_wdg"},                 {"left front foot", "L_frontPaw_wdg"},
        {"right front foot", "R_frontPaw_wdg"},   {"left hind foot", "L_hindPaw_wdg"},
        {"right hind foot", "R_hindPaw_wdg"},     {"tail root", "C_tail1_wdg"}};
    return specs;
}

// A limb's root: the fit finds where a limb leaves the body well, so chains stop there.
bool is_limb_root(const std::string& name) {
    return name == "L_shoulder_wdg" || name == "R_shoulder_wdg" || name == "L_hip_wdg" || name == "R_hip_wdg";
}

// A foot on the ground, which a marker above it (a knee) leaves where it is.
bool is_planted(const std::string& name) { return name == "L_ankle_wdg" || name == "R_ankle_wdg"; }

bool is_limb(const WidgetDef& d) { return d.type == "arm" || d.type == "leg" || d.type == "frontLeg" || d.type == "hindLeg"; }

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The anchor of widget `m`: the nearest widget above it that is a marker, locked, a limb root,
// or outside m's module. -1 for the template's root.
int anchor_of(const WidgetSet& set, int m, const std::vector<bool>& is_marker) {
    const std::string& module = set.widgets[m].def.module;
    for (int p = set.find(set.widgets[m].def.parent); p >= 0; p = set.find(set.widgets[p].def.parent)) {
        const Widget& w = set.widgets[p];
        if (is_marker[p] || w.locked || is_limb_root(w.def.name) || w.def.module != module) return p;
    }
    return -1;
}

// Moves `x` across the limb plane (normal `n`) to halfway between the skin on either side, when
// both sides are hit within `reach`: the limb's middle, with the bend (in the plane) kept.
glm::vec3 centre_across(const Mesh& mesh, const glm::vec3& x, const glm::vec3& n, float reach) {
    const std::vector<float> ahead = ray_hits(mesh, {x, n}), behind = ray_hits(mesh, {x, -n});
    if (ahead.empty() || behind.empty() || ahead.front() > reach || behind.front() > reach) return x;
    return x + n * (0.5f * (ahead.front() - behind.front()));
}

// One marker applied: S on the subtree below the anchor holding `m`; limb joints strictly
// between the anchor and `m` centred across the limb plane.
void apply_marker(WidgetSet& set, const Mesh& mesh, int m, int anchor, const glm::vec3& target,
                  const std::vector<bool>& is_marker) {
    // Under the template's root (the groin's anchor, on the ground) turning and scaling about
    // it would stretch the whole body: there the marker translates what it carries.
    const bool turn = anchor >= 0 && !set.widgets[anchor].def.parent.empty();
    const glm::vec3 a = anchor >= 0 ? set.widgets[anchor].position : glm::vec3(0.0f);
    const glm::vec3 from = set.widgets[m].position;
    // The chain from the anchor down to m, and the anchor's child on it (the subtree's top).
    std::vector<int> chain;
    int top = m;
    for (int p = m; p >= 0 && p != anchor; p = set.find(set.widgets[p].def.parent)) {
        chain.push_back(p);
        top = p;
    }
    const bool mirror = set.mirror.enabled;
    std::vector<bool> carried(set.size(), false);
    for (size_t i = 0; i < set.size(); ++i) {
        const int parent = set.find(set.widgets[i].def.parent);
        const bool below = int(i) == top || (parent >= 0 && carried[parent]);
        carried[i] = below && !is_planted(set.widgets[i].def.name);
    }
    for (size_t i = 0; i < set.size(); ++i) {
        Widget& w = set.widgets[i];
        if (!carried[i] || w.locked || (mirror && w.def.side == Side::Right && set.mirror_of(int(i)) >= 0)) continue;
        const glm::vec3 p = turn ? map_similar(w.position, a, from, a, target) : w.position + (target - from);
        if (finite(p)) w.position = p;
    }
    set.widgets[m].position = target;
    const glm::vec3 span = target - a;
    for (int k : chain) {
        Widget& w = set.widgets[k];
        if (k == m || !turn || is_marker[k] || w.locked || w.def.pivot_only || !is_limb(w.def)) continue;
        const glm::vec3 n = glm::cross(span, w.position - a);
        if (!(glm::length(n) > 1e-9f * glm::dot(span, span))) continue;  // on the line: no plane
        w.position = centre_across(mesh, w.position, glm::normalize(n), glm::length(span));
    }
}

}  // namespace

std::vector<Marker> make_markers(const WidgetSet& set) {
    const bool biped = set.find("C_hips_wdg") >= 0 && set.find("L_wrist_wdg") >= 0;
    const bool quadruped = set.find("C_pelvis_wdg") >= 0 && set.find("L_hindPaw_wdg") >= 0;
    std::vector<Marker> markers;
    if (!biped && !quadruped) return markers;
    for (const MarkerSpec& s : biped ? biped_markers() : quadruped_markers())
        if (const int i = set.find(s.widget); i >= 0) markers.push_back({s.label, s.widget, set.widgets[i].position});
    return markers;
}

void move_marker(std::vector<Marker>& markers, const WidgetSet& set, int i, glm::vec3 p) {
    if (i < 0 || i >= int(markers.size()) || !finite(p)) return;
    const int w = set.find(markers[i].widget);
    if (w < 0) return;
    if (set.widgets[w].def.side == Side::Center && set.mirror.centre_on_plane) p.x = 0.0f;
    markers[i].position = p;
    const int partner = set.mirror.enabled ? set.mirror_of(w) : -1;
    if (partner < 0) return;
    for (Marker& other : markers)
        if (other.widget == set.widgets[partner].def.name) other.position = mirror_point(p);
}

std::vector<std::string> fit_markers(WidgetSet& set, const Mesh& mesh, const std::vector<Marker>& markers) {
    const WidgetSet before = set;
    std::vector<bool> is_marker(set.size(), false);
    std::vector<std::pair<int, glm::vec3>> order;  // (widget, marker position), parents first
    for (const Marker& k : markers) {
        const int i = set.find(k.widget);
        if (i < 0 || !finite(k.position)) continue;
        is_marker[i] = true;
        const Widget& w = set.widgets[i];
        if (w.locked || (set.mirror.enabled && w.def.side == Side::Right && set.mirror_of(i) >= 0)) continue;
        glm::vec3 p = k.position;
        if (w.def.side == Side::Center && set.mirror.centre_on_plane) p.x = 0.0f;
        order.push_back({i, p});
    }
    std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [m, target] : order) {
        if (set.widgets[m].position == target) continue;  // S would be the identity
        apply_marker(set, mesh, m, anchor_of(set, m, is_marker), target, is_marker);
    }
    std::vector<std::string> moved;
    for (size_t i = 0; i < set.size(); ++i) {
        Widget& w = set.widgets[i];
        if (w.position == before.widgets[i].position) continue;
        if (w.def.side == Side::Center && set.mirror.centre_on_plane) w.position.x = 0.0f;
        if (const int partner = set.mirror_of(int(i)); set.mirror.enabled && partner >= 0 && w.def.side == Side::Left)
            set.widgets[partner].position = mirror_point(w.position);
    }
    for (size_t i = 0; i < set.size(); ++i)
        if (set.widgets[i].position != before.widgets[i].position) moved.push_back(set.widgets[i].def.name);
    return moved;
}

}  // namespace rs
