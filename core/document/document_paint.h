// The Document's weight painting state (its methods are in the "weight painting" section of
// core/document/document.h, implemented in document_paint.cpp): the brush's surface for the
// open mesh, the locked joints, each joint's mirror twin, and the painting undo history.
//
// How painted weights live beside the automatic ones: the weights job computes the automatic
// weights after each build; the project's painted record (core/project/painted_weights.h) is
// then written over them, by joint name. After every stroke or command the record is taken
// again from the difference, so save, autosave, export and the next build always see it.
#pragma once
#include "core/document/weights_history.h"
#include "core/rig/skeleton.h"
#include "core/skin/paint_brush.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace rs {

struct PaintSession {
    bool active = false;                 // the Paint Weights mode (rig mode only)
    std::optional<WeightPainter> painter;  // built on first use for the open mesh
    uint64_t painter_mesh = 0;           // Revisions::mesh it was built for
    PaintLocks locks;                    // by joint index
    std::vector<int> bone_mirror;        // per joint its mirror twin (or -1), per build
    WeightsHistory history;              // strokes and commands
    std::optional<SkinWeights> stroke_start;  // the weights when the stroke began
    std::optional<SkinWeights> automatic;     // the weights job's result, before painting
};

// Per joint its mirror twin: the deform bones' mirror image (mirror_bones, as the automatic
// weights pair them, within 1e-3 of the skeleton's size), else the joint named as its mirror
// (L_ <-> R_), else -1.
std::vector<int> joint_twins(const Skeleton& skeleton);

}  // namespace rs
