// The last step of a fit: a joint widget that ended outside the skin (a thin tail tip, a
// clavicle in a narrow chest, an ear) moves to the centre of the nearest cross-section of the
// body through it, so that no guide check reports it outside.
#pragma once
#include "core/fit/fit_tools.h"
#include "core/fit/mesh_slicer.h"
#include "core/geom/inside_mesh.h"

namespace rs {

// For each fitted left or centre joint widget (not pivots, not locked, not the root: the
// placement control stays on the ground) outside `inside` by more
// than `tolerance`: the three axis-aligned sections through it are cut, and the widget moves to
// the centre of the section piece nearest to it (in that piece's plane) whose centre is inside,
// the nearest such centre of the three within FitParams::pull_reach of the widget's bone length
// and, for a left widget, at least pull_keep_side of its distance from the mirror plane x = 0. A left widget whose
// section centre lies nearer the plane than that stops halfway through the first stretch of
// skin on its way to the centre (a hip just outside a flank stays by the flank, not down in
// the leg's column). With none, the widget comes back along its bone to the first point
// inside (from the widget), on the same terms, or stays. A chain's end (no joint hangs from
// it) tries a centre within one bone's length first, then the way back along its bone, then
// the further centres. Right partners follow as mirror images. Confidence is multiplied by
// kConfidenceOutside for a widget moved, and one note counts them. Returns how many moved.
int pull_inside(FitTarget& t, const MeshSlicer& slicer, const InsideMesh& inside, float tolerance, float link);

}  // namespace rs
