// The Markers mode of the viewport (Mixamo-style): the markers (core/fit/fit_markers.h) start
// at their widgets, the user drags them (left drag, at their depth; Shift snaps into the limb
// under the cursor, as for widgets), and Apply refits the rest from them as one undo step.
// View state only until Apply: the document changes then.
#pragma once
#include "core/document/document.h"
#include "core/fit/fit_markers.h"
#include "render/camera.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace rs {

// The marker under a window pixel (within `max_pixels` of its centre, the nearest), or -1.
int pick_marker(const std::vector<Marker>& markers, const Camera& camera, glm::vec2 pixel, int width, int height,
                float max_pixels = 12.0f);

class MarkerMode {
public:
    bool active() const { return active_; }
    const std::vector<Marker>& markers() const { return markers_; }
    int dragged() const { return dragged_; }

    void start(Document& doc);  // markers at the widgets; a template without markers says so
    void apply(Document& doc);        // apply_markers, then back to the widgets
    void cancel();
    // Leaves the mode when another mesh was opened, the rig was shown or the widgets changed
    // under it (an undo): the markers were made for other widgets.
    void follow(const Document& doc);

    // The viewport's mouse while the mode is on: a left press on a marker starts dragging it
    // (a press elsewhere does nothing: widgets are not edited in this mode), the drag moves it
    // (its mirror partner follows), the release ends it. True when the mouse was used (the
    // caller then leaves it alone); camera buttons and Alt are left to the caller.
    bool handle_mouse(const Document& doc, const Camera& camera, glm::vec2 mouse, int width, int height);

private:
    bool active_ = false;
    std::vector<Marker> markers_;
    int dragged_ = -1;
    glm::vec3 grab_offset_{0.0f}, anchor_{0.0f};
    uint64_t mesh_revision_ = 0;
    WidgetSet widgets_;  // the widgets the markers were made for
};

}  // namespace rs
