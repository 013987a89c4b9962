#include "core/document/document_fit.h"

#include "core/fit/auto_fit.h"
#include "core/fit/fit_report_json.h"

namespace rs {

namespace {

int count_moved(const WidgetSet& before, const WidgetSet& after) {
    int n = 0;
    for (size_t i = 0; i < before.size() && i < after.size(); ++i) n += before.widgets[i].position != after.widgets[i].position;
    return n;
}

std::string skip_note(const FitReport& report) {
    for (const std::string& n : report.notes)
        if (n.rfind("fit skipped", 0) == 0) return n;
    return "fit skipped";
}

}  // namespace

WidgetSet document_placed(const Document& doc) {
    try {
        const Scene& s = doc.scene();
        return placed_for(s.project.widgets, load_template(template_path(s.project.template_name)), s.bounds);
    } catch (const std::exception&) {
        return {};
    }
}

int locked_count(const WidgetSet& set) {
    int n = 0;
    for (const Widget& w : set.widgets) n += w.locked;
    return n;
}

int auto_fit(Document& doc) {
    const WidgetSet placed = document_placed(doc);
    if (!placed.size()) {
        doc.report("Auto-fit: the template '" + doc.scene().project.template_name + "' does not load", true);
        return 0;
    }
    WidgetSet next = doc.widgets();
    FitReport report = refit_unlocked(next, placed, doc.scene().mesh);
    if (!report.fitted) {  // the widgets stay as they are: nothing to fit them to
        doc.report("Auto-fit: " + skip_note(report));
        return 0;
    }
    const int moved = count_moved(doc.widgets(), next), kept = locked_count(next);
    doc.replace_widgets(std::move(next), "Auto-fit: " + std::to_string(moved) + " widgets moved, " + std::to_string(kept) + " kept (locked)",
                        std::move(report));
    return moved;
}

bool fit_chain(Document& doc, int end) {
    const WidgetSet& set = doc.widgets();
    if (end < 0 || end >= int(set.size())) {
        doc.report("Fit chain: select the end widget of a chain (a wrist, ankle, head or tail tip)");
        return false;
    }
    int from = end;  // a right end follows its left partner while mirroring is on
    if (set.mirror.enabled && set.widgets[end].def.side == Side::Right && set.mirror_of(end) >= 0) from = set.mirror_of(end);
    const std::string& name = set.widgets[from].def.name;
    WidgetSet next = set;
    const std::vector<std::string> moved = refit_chain(next, document_placed(doc), name);
    for (const std::string& m : moved)  // what the user placed stays
        if (const int i = next.find(m); i >= 0 && next.widgets[i].locked) next.widgets[i].position = set.widgets[i].position;
    const int n = count_moved(set, next);
    if (n == 0) {
        doc.report("Fit chain: " + name + " ends no chain with widgets to re-place");
        return false;
    }
    doc.replace_widgets(std::move(next), "Fit chain: " + std::to_string(n) + " widgets re-placed up to " + name);
    return true;
}

int apply_markers(Document& doc, const std::vector<Marker>& markers) {
    const WidgetSet& set = doc.widgets();
    WidgetSet next = set;
    fit_markers(next, doc.scene().mesh, markers);
    for (const Marker& k : markers)  // a marker the user moved is a widget the user placed
        if (const int i = set.find(k.widget); i >= 0 && k.position != set.widgets[i].position) set_locked(next, i, true);
    const int n = count_moved(set, next);
    doc.replace_widgets(std::move(next), "Markers applied: " + std::to_string(n) + " widgets moved");
    return n;
}

void set_widget_locked(Document& doc, int index, bool locked) {
    if (index < 0 || index >= int(doc.widgets().size())) return;
    WidgetSet next = doc.widgets();
    set_locked(next, index, locked);
    const std::string message = (locked ? "Locked " : "Unlocked ") + next.widgets[index].def.name;
    doc.replace_widgets(std::move(next), message);
}

void unlock_all(Document& doc) {
    WidgetSet next = doc.widgets();
    const int n = locked_count(next);
    for (Widget& w : next.widgets) w.locked = false;
    doc.replace_widgets(std::move(next), "Unlocked " + std::to_string(n) + " widgets");
}

std::vector<std::pair<int, float>> least_sure_widgets(const Document& doc, size_t count) {
    const WidgetSet& set = doc.widgets();
    std::vector<std::pair<int, float>> out;
    for (const auto& [name, c] : least_confident(doc.scene().fit)) {
        const int i = set.find(name);
        if (i < 0 || set.widgets[i].locked || (set.widgets[i].def.side == Side::Right && set.mirror_of(i) >= 0)) continue;
        if (out.size() == count) break;
        out.push_back({i, c});
    }
    return out;
}

std::vector<int> low_confidence_widgets(const Document& doc) {
    const WidgetSet& set = doc.widgets();
    std::vector<int> out;
    for (const auto& [name, c] : doc.scene().fit.confidence)
        if (const int i = set.find(name); i >= 0 && c < kLowConfidence && !set.widgets[i].locked) out.push_back(i);
    return out;
}

}  // namespace rs
