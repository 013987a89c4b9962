// Markers, as Mixamo asks for them: a handful of landmarks (chin, wrists, elbows, knees, groin;
// for a quadruped the chin, the four feet and the tail root) that the user drags onto the
// character instead of every widget. Applying them makes them constraints and refits the rest
// from them.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

#include <string>
#include <vector>

namespace rs {

struct Marker {
    std::string label;   // what the user reads: "chin", "left wrist", ...
    std::string widget;  // the widget it stands for: "C_jawEnd_wdg", "L_wrist_wdg", ...
    glm::vec3 position{0.0f};
};

// The markers of the set's template, both sides, at their widgets' current positions (the
// fitted ones after a load). Biped (C_hips_wdg, L_wrist_wdg): chin, wrists, elbows, knees,
// groin; quadruped (C_pelvis_wdg, L_hindPaw_wdg): chin, four feet, tail root. Markers whose
// widget the set lacks are left out; another template gets none.
std::vector<Marker> make_markers(const WidgetSet& set);

// Moves marker `i` as WidgetSet::move moves a widget: with mirroring on, the partner marker
// (of the widget's mirror partner) goes to the exact mirror image, and a right marker is driven
// from its left one; a centre marker stays on X = 0 when the set keeps centre widgets there.
void move_marker(std::vector<Marker>& markers, const WidgetSet& set, int i, glm::vec3 p);

// Applies the markers to `set` (positions in the mesh frame). Each marker's widget goes to its
// marker, parents first, and what hangs from it follows:
//  - the chain from the marker up to its anchor (the nearest widget above it that is a marker,
//    locked, a limb's root, or the parent of its module's first widget) and everything hanging
//    from that chain (a hand under a wrist, the head under the chin) are carried by the
//    similarity taking the anchor-to-widget segment onto the anchor-to-marker one (rotation
//    about the anchor, uniform scale; a translation when the anchor is the template's root,
//    as the groin's is); a foot on the ground (biped ankle) stays where it is;
//  - limb joints strictly inside such a chain (a quadruped's elbow and carpus between the
//    shoulder and a moved foot) are then centred in the limb's cross-section across the limb
//    plane (rays against `mesh`), keeping their bend.
// Locked widgets never move. With mirroring on, the right side ends as the exact mirror image
// of the left. A marker at its widget's exact position whose anchor has not moved changes
// nothing (the widgets stay bit-identical). Returns the names of the widgets that moved.
std::vector<std::string> fit_markers(WidgetSet& set, const Mesh& mesh, const std::vector<Marker>& markers);

}  // namespace rs
