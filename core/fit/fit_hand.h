// The fingers read from the mesh: separate fingers followed along their sections beyond the
// palm, or, for a mitten (no separate fingers), the finger chains spread across its width.
#pragma once
#include "core/fit/fit_tools.h"
#include "core/fit/mesh_slicer.h"

namespace rs {

// What fit_hand found on the left hand (the right is its mirror image).
struct HandFit {
    bool found = false;   // a hand was sectioned past the wrist
    int fingers = 0;      // separate fingers followed (the thumb not counted)
    bool thumb = false;   // a separate thumb followed
    bool mitten = false;  // fewer than four separate fingers: the chains were spread inside the hand
    float length = 0.0f;  // the hand's extent beyond the wrist, along the sectioning axis
};

// Re-places the left finger chains (thumb, index, middle, ring, pinky: NAME1..3 and NAMETip)
// from the wrist and elbow widgets already fitted; right partners follow as mirror images. The
// hand is cut across its direction from the wrist to where no section is left; going back from
// that end, each section piece is linked to the piece of the previous section it overlaps, and a
// piece that meets several is where those fingers leave the palm. Four or more separate fingers:
// each chain along its finger's section centres from that base to its end (the tip), extended
// back into the palm to the knuckle at the template's proportion of the hand's length (when
// that is nearer the wrist than the base), confidence kConfidenceMeasured. With five or more,
// the one furthest towards the index's side (the template's pinky-to-index direction) is the
// thumb, its first joint kThumbRootFraction of the way from the wrist to its base; with fewer
// than four, such a piece in the hand's first half is a mitten's thumb. Otherwise (a mitten)
// each finger chain's widgets are put in the hand's section at their template distance from
// the wrist, the four chains evenly across its width (at most the template's knuckle spacing),
// kConfidenceTemplate; a thumb not found keeps the template's place, carried onto the arm
// (pull_inside brings it in if need be). `link` as MeshSlicer::slice.
HandFit fit_hand(FitTarget& t, const MeshSlicer& s, float link);

// Constants, chosen a priori (only the makehuman body and two characters have finger joints).
constexpr int kHandSections = 48;            // sections per template hand length
constexpr float kHandSearchLengths = 2.0f;   // the hand is looked for this many template hand lengths past the wrist
constexpr float kHandRadius = 0.6f;          // of the template hand length: further pieces are not this hand
constexpr float kWristMargin = 0.25f;        // of the template hand length: the hand's mesh starts this far behind the wrist
constexpr float kFingerMinFraction = 0.12f;  // of the hand's length: shorter pieces are bumps, not fingers
constexpr float kThumbRootFraction = 0.5f;   // the thumb's first joint, from the wrist to the thumb's base
constexpr float kSpreadInset = 0.3f;         // a mitten chain keeps its carried offset out of the palm within this fraction of the thickness

}  // namespace rs
