// The first anatomy fit: a template's T-pose arms lowered to fit the mesh's width.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

namespace rs {

// For each left clavicle widget ("L_*clavicle_wdg"): if the arm below it (the clavicle's
// children, i.e. the shoulder, and everything under them) reaches further out than the mesh's
// half-width (measured from the mirror plane X = 0), rotates those widgets about the shoulder in
// the XY plane, downwards, until the furthest one is at kArmReachFraction of the half-width; the right partners are then set to
// the exact mirror images. An A-pose mesh is narrower than a T-pose template, so this turns the
// template's T into the mesh's A. Lengths along the arm are kept (a rigid rotation). Returns
// the largest angle applied, in radians (0 when nothing needed lowering).
float fit_arms(WidgetSet& set, const Bounds& bounds);

// The fingertips land just inside the silhouette rather than on its edge.
constexpr float kArmReachFraction = 0.97f;

}  // namespace rs
