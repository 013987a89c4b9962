#include "ui/view_state.h"

#include <algorithm>

namespace rs {

void ViewState::follow(const Document& doc) {
    if (doc.revisions().mesh != framed_mesh) {
        framed_mesh = doc.revisions().mesh;
        selected_widget = -1;
        selected_widgets.clear();
        const std::string& path = doc.scene().project.mesh_path;
        if (path == framed_mesh_path) frame_all(doc);
        else set_view(View::Persp, doc);
        framed_mesh_path = path;
    }
    if (selected_widget >= int(doc.widgets().size())) selected_widget = -1;
}

void ViewState::frame_all(const Document& doc) { camera.frame(doc.scene().bounds); }

void ViewState::frame_selected(const Document& doc) {
    const int control = doc.rig_mode() ? doc.active_control() : -1;
    if (control < 0 && selected_widget < 0) return frame_all(doc);
    const glm::vec3 s = doc.scene().bounds.size();
    camera.target = control >= 0 ? glm::vec3(doc.rig_state().world[doc.rig()->controls[control].node][3])
                                 : doc.widgets().widgets[selected_widget].position;
    camera.distance = std::max({s.x, s.y, s.z}) * 0.6f;
}

void ViewState::set_view(View view, const Document& doc) {
    camera.set_view(view);
    frame_all(doc);
}

bool ViewState::xray(const Document& doc) const { return doc.rig_mode() ? xray_pose : doc.scene().project.options.xray; }

void ViewState::toggle_xray(Document& doc) {
    if (doc.rig_mode()) xray_pose = !xray_pose;
    else doc.set_xray(!doc.scene().project.options.xray);
}

}  // namespace rs
