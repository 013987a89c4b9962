#include "ui/marker_mode.h"

#include "core/document/document_fit.h"
#include "core/document/undo_stack.h"
#include "ui/widget_picking.h"

#include <imgui.h>

namespace rs {

int pick_marker(const std::vector<Marker>& markers, const Camera& camera, glm::vec2 pixel, int width, int height,
                float max_pixels) {
    int best = -1;
    float best_d = max_pixels;
    for (size_t i = 0; i < markers.size(); ++i) {
        const glm::vec3 s = camera.project(markers[i].position, width, height);
        if (s.z < -1.0f || s.z > 1.0f) continue;
        const float d = glm::length(glm::vec2(s) - pixel);
        if (d <= best_d) {
            best = int(i);
            best_d = d;
        }
    }
    return best;
}

void MarkerMode::start(Document& doc) {
    markers_ = make_markers(doc.widgets());
    if (markers_.empty()) {
        doc.show_status("Markers: the " + doc.scene().project.template_name + " template has none (biped and quadruped do)");
        return;
    }
    active_ = true;
    dragged_ = -1;
    widgets_ = doc.widgets();
    mesh_revision_ = doc.revisions().mesh;
    doc.show_status("Markers: drag them onto the body, then Apply (Enter); Escape cancels");
}

void MarkerMode::apply(Document& doc) {
    if (active_) apply_markers(doc, markers_);
    cancel();
}

void MarkerMode::cancel() {
    active_ = false;
    dragged_ = -1;
    markers_.clear();
}

void MarkerMode::follow(const Document& doc) {
    if (active_ && (doc.rig_mode() || doc.revisions().mesh != mesh_revision_ || !same_widgets(doc.widgets(), widgets_))) cancel();
}

bool MarkerMode::handle_mouse(const Document& doc, const Camera& camera, glm::vec2 mouse, int width, int height) {
    if (!active_) return false;
    const ImGuiIO& io = ImGui::GetIO();
    if (dragged_ < 0) {
        if (io.KeyAlt || !ImGui::IsMouseClicked(0)) return false;
        dragged_ = pick_marker(markers_, camera, mouse, width, height);
        if (dragged_ < 0) return true;  // a click beside the markers grabs no widget in this mode
        anchor_ = markers_[dragged_].position;
        grab_offset_ = anchor_ - drag_position(doc.scene().mesh, camera, anchor_, mouse, width, height, false);
        return true;
    }
    const bool snap = io.KeyShift;
    glm::vec3 p = drag_position(doc.scene().mesh, camera, anchor_, mouse, width, height, snap);
    if (!snap) p += grab_offset_;
    move_marker(markers_, doc.widgets(), dragged_, p);
    if (!ImGui::IsMouseDown(0)) dragged_ = -1;
    return true;
}

}  // namespace rs
