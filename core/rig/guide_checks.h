// Live guide checks: problems in the widget placement that the rig build would suffer from,
// each shown next to the widget it concerns while the user drags, and listed in the report of
// `rigstudio build`. Cheap enough to run on every widget move: about 0.1 ms for the 76-widget
// biped on a 37k-triangle mesh, with the mesh's GuideContext built once (about 15 ms).
//
// Kinds (one line each, naming the widget(s), with a one-line fix):
//   zero_length   Error    a joint on top of its parent: a bone of zero length
//   straight_limb Warning  a limb's elbow/knee (or a whole finger) with no bend: bend direction unknown
//   flipped_bend  Warning  an elbow/knee/stifle bending opposite to the template's default, or a
//                          left limb not bending as the mirror image of its right partner
//   outside_mesh  Warning  a joint outside the closed mesh by more than 1% of the height (not
//                          the root, which stands on the ground, nor tips and ends such as
//                          fingertips, toes and the head end, which may sit on the skin)
//   folded_chain  Warning  a chain turning back on itself
//   short_bone    Warning  a bone much shorter than its neighbours in the chain
#pragma once
#include "core/geom/inside_mesh.h"
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

#include <string>
#include <vector>

namespace rs {

enum class GuideSeverity { Warning, Error };
const char* severity_name(GuideSeverity severity);  // "warning", "error"

struct GuideIssue {
    std::string widget;   // the widget it is shown next to
    std::string kind;     // "zero_length", "straight_limb", ... (see above)
    GuideSeverity severity = GuideSeverity::Warning;
    std::string message;  // one line naming the widget(s)
    std::string fix;      // one line: what to do about it
};

// What the checks need of the mesh, built once per mesh (tens of milliseconds) and kept by the
// caller while the user drags.
struct GuideContext {
    InsideMesh inside;
};
GuideContext make_guide_context(const Mesh& mesh);

// Thresholds, as fractions of the character height (bounds' size along Y) or in degrees.
constexpr float kZeroBoneFraction = 1e-4f;  // a bone shorter than this is zero_length
constexpr float kStraightDegrees = 3.0f;    // a bend below this is straight
constexpr float kFoldedDegrees = 150.0f;    // consecutive bones turning more than this fold
constexpr float kShortBoneFraction = 0.15f; // of the mean length of the neighbouring bones
constexpr float kOutsideFraction = 0.01f;   // a joint this far out of the skin is outside

// Every issue of the placement: zero_length errors first, then straight_limb, flipped_bend,
// outside_mesh, folded_chain and short_bone, each in widget order. `mesh` may be null (no outside_mesh
// check). `defaults` is the template as placed on this mesh before the user moved anything
// (place_template); null skips the comparison with the template's bend directions, and a
// widget it lacks (an added part) is compared with its mirror partner only. Pivot widgets
// (heel, bank) are not joints and are never checked; non-finite positions are skipped.
std::vector<GuideIssue> check_guides(const WidgetSet& widgets, const GuideContext* mesh, const Bounds& bounds,
                                     const WidgetSet* defaults = nullptr);

bool has_guide_errors(const std::vector<GuideIssue>& issues);
// "error: zero_length: L_knee_wdg sits on ... Fix: move ..." for the build report.
std::string format_guide_issue(const GuideIssue& issue);

}  // namespace rs
