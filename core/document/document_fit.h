// The editor's fitting commands over a Document, each one undo step: Auto-fit (refit every
// widget the user has not moved), Fit chain (re-place a chain after its end moved), Markers
// (Mixamo-style landmarks that the rest refits from), and the locks that say which widgets
// the user placed. The fitting itself is core/fit (auto_fit.h, fit_markers.h).
#pragma once
#include "core/document/document.h"
#include "core/fit/fit_markers.h"

#include <string>
#include <utility>
#include <vector>

namespace rs {

// The document's template as placed on its bounds, for the widgets it has (placed_for); empty
// when the project's template does not load.
WidgetSet document_placed(const Document& doc);

// Refits every unlocked widget to the mesh (refit_unlocked). Reports "Auto-fit: N widgets
// moved, M kept (locked)", or why the fit was skipped; the confidence shown becomes the new
// fit's. Returns the number of widgets moved (0 when skipped).
int auto_fit(Document& doc);

// Fit chain from the end widget `end` (a wrist, ankle, head, tail tip; with mirroring on a right
// end refits from its left partner): refit_chain. False, with a message saying why, when the
// widget ends no chain.
bool fit_chain(Document& doc, int end);

// Applies markers (fit_markers) and locks the markers' widgets, which the user placed.
// Reports how many widgets moved. Returns that number.
int apply_markers(Document& doc, const std::vector<Marker>& markers);

// Locks or unlocks one widget with its mirror partner; unlock_all unlocks every widget.
void set_widget_locked(Document& doc, int index, bool locked);
void unlock_all(Document& doc);
int locked_count(const WidgetSet& set);

// Below this confidence the viewport marks a widget ("look here first"): what the fit took
// from the template's proportions (0.3), or a measured widget pulled inside (0.45).
constexpr float kLowConfidence = 0.5f;

// The `count` least sure widgets of the last fit, least sure first: left and centre widgets
// only (a right one has its partner's confidence), none locked.
std::vector<std::pair<int, float>> least_sure_widgets(const Document& doc, size_t count);
// Every unlocked widget under kLowConfidence (both sides), by index.
std::vector<int> low_confidence_widgets(const Document& doc);

}  // namespace rs
