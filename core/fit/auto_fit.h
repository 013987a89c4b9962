// Fitting a placed template to the mesh itself: the entry points the scene, the command line
// and the editor's Auto-fit and Fit chain commands call.
#pragma once
#include "core/fit/fit_params.h"
#include "core/fit/fit_report.h"
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

#include <string>
#include <vector>

namespace rs {

// A joint farther than this fraction of the height outside the skin is outside (as the guide
// checks count it).
constexpr float kOutsideTolerance = 0.01f;
// A limb's middle joint stays at least this fraction of the limb's length off its straight
// line, on the template's side: the guide checks call a bend under 3 degrees straight.
constexpr float kMinBendFraction = 0.03f;
// A fitted bone shorter than this fraction of the height is undone (the template's kept).
constexpr float kMinBoneFraction = 1e-3f;

// "biped" or "quadruped" from the mesh's shape (its feet on the ground, one or two a side);
// `fallback` when the shape says neither (a sphere, a robe to the ground).
std::string choose_template(const Mesh& mesh, const std::string& fallback);

// Fits every widget of `set` not named in `locked` to `mesh`. `placed` is the same template as
// placed on the mesh's bounds (place_template): its proportions guide the fit. The set's
// template is recognised by its widgets (a biped's C_hips_wdg and arms, a quadruped's
// C_pelvis_wdg). When the mesh shows no legs, or a different body than the template's, the
// set is left as it is and the report says why. Never throws on bad geometry.
FitReport fit_widgets(WidgetSet& set, const WidgetSet& placed, const Mesh& mesh, const std::vector<std::string>& locked = {},
                      const FitParams& params = {});

// Places a whole-character template on a mesh and fits it: place_template, then for a biped
// with a tail the tail part attached under the hips, then fit_widgets. With `fit` false only
// the bounds placement (the report says the fit was skipped). Throws InputError as
// place_template does (a part template, empty bounds).
WidgetSet place_and_fit(const WidgetTemplate& t, const Mesh& mesh, const Bounds& bounds, bool fit, FitReport& report,
                        const FitParams& params = {});

// "Fit chain": after the user moved the end widget `end` of a chain, re-places the widgets
// between the chain's root (the first widget of its module) and `end` by the template's
// proportions and bend (the similarity taking the placed template's root-to-end segment onto
// the current one). Widgets under `end` keep their offsets from it. Left widgets drive their
// mirror partners. Returns the names moved; empty when `end` has no chain.
std::vector<std::string> refit_chain(WidgetSet& set, const WidgetSet& placed, const std::string& end);

// ---- locks: widgets the user placed, which Auto-fit keeps ----
std::vector<std::string> locked_widgets(const WidgetSet& set);  // names, for fit_widgets' `locked`
// Locks or unlocks a widget together with its mirror partner (a pair shares one lock).
void set_locked(WidgetSet& set, int index, bool locked);

// The template `t` as placed on `bounds` for the widgets of `set` (what fit_widgets and
// refit_chain take as `placed`): place_template, the tail part under the hips when `set` has
// one that `t` lacks (as place_and_fit adds it), and any other widget `t` lacks (a part the
// user added) at its position in `set`.
WidgetSet placed_for(const WidgetSet& set, const WidgetTemplate& t, const Bounds& bounds);

// Auto-fit: every unlocked widget goes back to its placement in `placed`, then fit_widgets
// refits it with the locked ones kept. On an unlocked set this gives exactly what opening the
// mesh gave (place_and_fit).
FitReport refit_unlocked(WidgetSet& set, const WidgetSet& placed, const Mesh& mesh, const FitParams& params = {});

}  // namespace rs
