#include "core/fit/auto_fit.h"

#include "core/base/input_error.h"
#include "core/fit/body_parts.h"
#include "core/fit/fit_biped.h"
#include "core/fit/fit_quadruped.h"
#include "core/fit/fit_tail.h"
#include "core/fit/fit_tools.h"
#include "core/fit/place_template.h"
#include "core/fit/pull_inside.h"
#include "core/geom/inside_mesh.h"
#include "core/widgets/add_part.h"

#include <algorithm>
#include <array>

namespace rs {

namespace {

std::string template_kind(const WidgetSet& set) {
    if (set.find("C_pelvis_wdg") >= 0 && set.find("L_hindPaw_wdg") >= 0) return "quadruped";
    if (set.find("C_hips_wdg") >= 0 && set.find("L_wrist_wdg") >= 0 && set.find("L_ankle_wdg") >= 0) return "biped";
    return "";
}

std::vector<std::string> tail_chain(const WidgetSet& set, const std::string& base) {
    std::vector<std::string> chain{base};
    for (const Widget& w : set.widgets)
        if (w.def.module == "C_tail") chain.push_back(w.def.name);
    return chain;
}

// A joint widget the fit put on its parent (a zero-length bone, which no build accepts) goes
// back to the template placement, which has none.
void keep_bones_apart(WidgetSet& set, const WidgetSet& placed, float height, FitReport& report) {
    for (size_t i = 0; i < set.size(); ++i) {
        const int p = set.find(set.widgets[i].def.parent);
        const int q = placed.find(set.widgets[i].def.name);
        if (p < 0 || q < 0 || glm::length(set.widgets[i].position - set.widgets[p].position) > kMinBoneFraction * height) continue;
        set.widgets[i].position = placed.widgets[q].position;
        report.confidence[set.widgets[i].def.name] = kConfidenceTemplate;
        report.notes.push_back(set.widgets[i].def.name + " landed on its parent: template placement kept");
    }
}

// Widgets still outside the skin after pull_inside are less sure.
void mark_outside(const WidgetSet& set, const InsideMesh& inside, float tolerance, FitReport& report) {
    for (const Widget& w : set.widgets) {
        auto it = report.confidence.find(w.def.name);
        if (it != report.confidence.end() && !w.def.pivot_only && inside.outside_by_more_than(w.position, tolerance))
            it->second *= kConfidenceOutside;
    }
}

// fit_widgets with the mesh's sections and parts already read.
FitReport fit_parts(WidgetSet& set, const WidgetSet& placed, const Mesh& mesh, const MeshSlicer& slicer, const BodyParts& parts,
                    const std::vector<std::string>& locked, const FitParams& params) {
    FitReport report;
    const std::string kind = template_kind(set);
    if (kind.empty()) {
        report.notes.push_back("fit skipped: the template is neither the biped nor the quadruped");
        return report;
    }
    report.kind = parts.kind;
    if (parts.kind.empty()) {
        report.notes.push_back("fit skipped: " + parts.why + "; the widgets keep the bounds placement");
        return report;
    }
    if (parts.kind != kind) {
        report.notes.push_back("fit skipped: the mesh looks like a " + parts.kind + ", the template is the " + kind);
        return report;
    }
    for (const auto& legs : {parts.left_legs, parts.right_legs})
        for (const LimbTrack& l : legs)
            if (l.samples.size() < 3) {
                report.notes.push_back("fit skipped: a leg too short to follow; the widgets keep the bounds placement");
                return report;
            }
    FitTarget target{set, placed, &locked, report, params};
    if (kind == "biped") {
        fit_biped(target, slicer, parts);
        if (set.find("C_tail1_wdg") >= 0) fit_tail(target, slicer, parts, tail_chain(set, "C_hips_wdg"), target.at("C_hips_wdg").z);
    } else {
        fit_quadruped(target, slicer, parts);
    }
    // Bends the template's way (a straight or reversed knee would make the build guess).
    for (const auto& [a, b, c] : std::vector<std::array<const char*, 3>>{{"L_hip_wdg", "L_knee_wdg", "L_ankle_wdg"},
                                                                        {"L_shoulder_wdg", "L_elbow_wdg", "L_wrist_wdg"},
                                                                        {"L_hip_wdg", "L_stifle_wdg", "L_hock_wdg"},
                                                                        {"L_shoulder_wdg", "L_elbow_wdg", "L_carpus_wdg"}})
        if (keep_bend(target, a, b, c, kMinBendFraction)) report.notes.push_back(std::string(b) + " turned to bend the template's way");
    // What no part of the fit measured (the root, a part the template has and the mesh lacks)
    // keeps the template placement, and says so.
    for (const Widget& w : set.widgets)
        if (!target.is_locked(w.def.name) && !report.confidence.count(w.def.name)) report.confidence[w.def.name] = kConfidenceTemplate;
    const InsideMesh inside(mesh);
    const float tolerance = kOutsideTolerance * slicer.bounds().size().y;
    pull_inside(target, slicer, inside, tolerance, parts.link);
    mark_outside(set, inside, tolerance, report);
    keep_bones_apart(set, placed, slicer.bounds().size().y, report);
    report.fitted = true;
    return report;
}

}  // namespace

std::string choose_template(const Mesh& mesh, const std::string& fallback) {
    const MeshSlicer slicer(mesh);
    const BodyParts parts = find_body_parts(slicer);
    return parts.kind.empty() ? fallback : parts.kind;
}

FitReport fit_widgets(WidgetSet& set, const WidgetSet& placed, const Mesh& mesh, const std::vector<std::string>& locked,
                      const FitParams& params) {
    const MeshSlicer slicer(mesh);
    return fit_parts(set, placed, mesh, slicer, find_body_parts(slicer), locked, params);
}

WidgetSet place_and_fit(const WidgetTemplate& t, const Mesh& mesh, const Bounds& bounds, bool fit, FitReport& report,
                        const FitParams& params) {
    WidgetSet set = place_template(t, bounds);
    report = {};
    if (!fit) {
        report.notes.push_back("fit skipped: asked for the bounds placement (--no-fit)");
        return set;
    }
    const WidgetSet from_template = set;
    const MeshSlicer slicer(mesh);
    const BodyParts parts = find_body_parts(slicer);
    if (parts.kind == "biped" && parts.tail && set.find("C_hips_wdg") >= 0 && set.find("C_tail1_wdg") < 0) {
        add_part(set, load_template(template_path("tail")), "C_hips_wdg", "", bounds);
        report.notes.push_back("tail part added under C_hips_wdg: the body reaches far behind the legs");
    }
    if (parts.kind == "biped" && parts.ears.found && set.find("C_head_wdg") >= 0 && set.find("L_ear1_wdg") < 0) {
        // The ears are a bonus: a missing or broken ear template must not fail the load.
        try {
            add_part(set, load_template(template_path("ear")), "C_head_wdg", "", bounds);
            report.notes.push_back("ear part added under C_head_wdg (one a side): long appendages rise from the skull");
        } catch (const InputError& e) {
            report.notes.push_back(std::string("ear part not added: ") + e.what());
        }
    }
    const WidgetSet placed = set;
    FitReport fitted = fit_parts(set, placed, mesh, slicer, parts, {}, params);
    fitted.notes.insert(fitted.notes.begin(), report.notes.begin(), report.notes.end());
    for (const Widget& w : set.widgets)
        if (from_template.find(w.def.name) < 0) fitted.parts_added.push_back(w.def.name);
    report = fitted;
    return set;
}

std::vector<std::string> refit_chain(WidgetSet& set, const WidgetSet& placed, const std::string& end) {
    const int e = set.find(end);
    if (e < 0) return {};
    // The chain: the parents of `end` within its module, up to the module's first widget.
    std::vector<int> chain{e};
    const std::string& module = set.widgets[e].def.module;
    for (int p = set.find(set.widgets[e].def.parent); p >= 0 && set.widgets[p].def.module == module;
         p = set.find(set.widgets[p].def.parent))
        chain.push_back(p);
    std::reverse(chain.begin(), chain.end());
    const std::string& root = set.widgets[chain.front()].def.name;
    if (chain.size() < 3 || placed.find(root) < 0 || placed.find(end) < 0) return {};
    FitReport report;
    FitTarget t{set, placed, nullptr, report, FitParams{}};
    const glm::vec3 p0 = t.template_at(root), p1 = t.template_at(end), a = t.at(root), b = t.at(end);
    std::vector<std::string> moved;
    for (size_t i = 1; i + 1 < chain.size(); ++i) {
        const std::string& name = set.widgets[chain[i]].def.name;
        t.put(name, map_similar(t.template_at(name), p0, p1, a, b), kConfidenceDerived);
        moved.push_back(name);
        const int m = set.mirror_of(chain[i]);
        if (m >= 0) moved.push_back(set.widgets[m].def.name);
    }
    return moved;
}

std::vector<std::string> locked_widgets(const WidgetSet& set) {
    std::vector<std::string> names;
    for (const Widget& w : set.widgets)
        if (w.locked) names.push_back(w.def.name);
    return names;
}

void set_locked(WidgetSet& set, int index, bool locked) {
    if (index < 0 || index >= int(set.size())) return;
    set.widgets[index].locked = locked;
    if (const int m = set.mirror_of(index); m >= 0) set.widgets[m].locked = locked;
}

WidgetSet placed_for(const WidgetSet& set, const WidgetTemplate& t, const Bounds& bounds) {
    WidgetSet placed = place_template(t, bounds);
    if (set.find("C_tail1_wdg") >= 0 && placed.find("C_tail1_wdg") < 0 && placed.find("C_hips_wdg") >= 0)
        add_part(placed, load_template(template_path("tail")), "C_hips_wdg", "", bounds);
    for (const Widget& w : set.widgets)  // parents first in `set`, so they are first here too
        if (placed.find(w.def.name) < 0) placed.widgets.push_back(w);
    placed.rebuild_index();
    placed.mirror = set.mirror;
    return placed;
}

FitReport refit_unlocked(WidgetSet& set, const WidgetSet& placed, const Mesh& mesh, const FitParams& params) {
    for (Widget& w : set.widgets)
        if (const int q = placed.find(w.def.name); q >= 0 && !w.locked) w.position = placed.widgets[q].position;
    return fit_widgets(set, placed, mesh, locked_widgets(set), params);
}

}  // namespace rs
