// The teaching view (issue #14), key T: the Explain window for the active control (what it
// drives and how, in the paper's terms, with its live numbers), the mechanisms' switches
// (pole vector, stretch, twist, foot roll, spline: re-evaluated without them, for teaching
// only), and the overlays in the viewport, redrawn every frame so they follow a drag.
#pragma once
#include "core/document/document.h"
#include "core/teach/rig_graph.h"
#include "render/camera.h"
#include "render/rig_drawing.h"
#include "render/scene_renderer.h"

#include <vector>

namespace rs {

struct TeachView {
    bool open = false;        // the Explain window and the overlays (T)
    bool graph_open = false;  // the rig graph window (G, ui/rig_graph_panel.h)
    int highlight_node = -1;  // a graph node clicked or hovered, ringed in the viewport
    // The graph of the built rig and the active control's path, remade when they change.
    RigGraph graph;
    uint64_t graph_rig = 0;
    ControlPath path;
    uint64_t path_pose = 0;
    int path_control = -1;
    bool path_scroll = false;  // a new path: the graph's columns scroll to it once
    int playback_stage = -1;   // build playback: the stage shown (core/teach/build_stages.h), -1 off
};

// The Explain window; the switches go to the document (Document::set_teach_switches).
void draw_teach_panel(Document& doc, TeachView& teach);

// Appends the active control's overlay while Explain is open, and the highlighted graph node's
// ring while Explain or the graph is.
void teach_overlay(const Document& doc, const TeachView& teach, const Camera& camera, int height,
                   std::vector<OverlayLine>& out);

// Build playback: the controls of stages after the one shown are hidden (looks per control,
// as ui/control_looks.h makes them).
void apply_build_playback(const Document& doc, const TeachView& teach, std::vector<ControlLook>& looks);

// T opens and closes the teaching view, G the rig graph (rig mode, no text field active).
void teach_keys(const Document& doc, TeachView& teach);

}  // namespace rs
