#include "ui/viewport_input.h"

#include "ui/control_looks.h"
#include "ui/control_picking.h"
#include "ui/curve_view_panel.h"
#include "ui/fit_panel.h"
#include "ui/timeline_panel.h"
#include "ui/widget_picking.h"
#include "ui/widget_selection.h"
#include "core/widgets/widget_groups.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

namespace rs {

void ViewportInput::update(Document& doc, ViewState& view, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    width_ = width;
    height_ = height;
    if (doc.rig_mode()) transform_.finish(doc, true);
    if (!io.WantCaptureMouse || drag_ != Drag::None || view.paint.stroking()) handle_mouse(doc, view, width, height);
    if (!io.WantTextInput) handle_keys(doc, view);
    draw_box();
}

void ViewportInput::handle_mouse(Document& doc, ViewState& view, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
    const glm::vec2 delta = mouse - last_;
    last_ = mouse;
    const Scene& scene = doc.scene();
    Camera& camera = view.camera;
    if (drag_ == Drag::None && !doc.rig_mode() && view.markers.handle_mouse(doc, camera, mouse, width, height)) return;
    if (drag_ == Drag::None && doc.paint_mode() && view.paint.handle_mouse(doc, camera, mouse, width, height)) return;

    if (drag_ == Drag::None && transform_.active()) {  // R / S: the cursor turns or scales, a click ends
        if (delta != glm::vec2(0.0f)) transform_.update(doc, mouse);
        if (ImGui::IsMouseClicked(0)) transform_.finish(doc, true);
        else if (ImGui::IsMouseClicked(1)) transform_.finish(doc, false);
        return;
    }
    if (drag_ == Drag::None) {
        show_hover_name(doc, view, mouse, width, height);
        if (io.MouseWheel != 0.0f) camera.zoom(std::pow(0.88f, io.MouseWheel));
        if (io.KeyAlt) {  // Maya: Alt + left orbits, middle pans, right zooms
            if (ImGui::IsMouseClicked(0)) drag_ = Drag::Orbit;
            else if (ImGui::IsMouseClicked(2)) drag_ = Drag::Pan;
            else if (ImGui::IsMouseClicked(1)) drag_ = Drag::Zoom;
        } else if (doc.rig_mode()) {
            if (!manipulator.dragging()) manipulator.hot_axis = manipulator.hit(doc, camera, mouse, width, height);
            if (ImGui::IsMouseClicked(0)) click_rig(doc, view, camera, mouse, width, height);
            else if (ImGui::IsMouseClicked(1)) drag_ = Drag::Orbit;
            else if (ImGui::IsMouseClicked(2)) drag_ = Drag::Pan;
        } else if (ImGui::IsMouseClicked(0)) {
            click_widgets(doc, view, mouse, width, height);
        } else if (ImGui::IsMouseClicked(1)) {
            drag_ = Drag::Orbit;  // plain right button orbits, middle pans, wheel zooms
        } else if (ImGui::IsMouseClicked(2)) {
            drag_ = Drag::Pan;
        }
        return;
    }

    switch (drag_) {
        case Drag::Widget: {
            // Shift pressed during the drag: into the middle of the limb under the cursor (a
            // Shift held since the click added to the selection instead).
            const bool snap = io.KeyShift && !shift_at_click_;
            glm::vec3 p = drag_position(scene.mesh, camera, anchor_, mouse, width, height, snap);
            if (!snap) p += grab_offset_;
            if (delta != glm::vec2(0.0f) || snap) doc.move_widgets(moving_, p - anchor_);
            break;
        }
        case Drag::Box: break;
        case Drag::Manipulator:
            if (delta != glm::vec2(0.0f)) manipulator.drag(doc, camera, mouse, width, height);
            break;
        case Drag::Orbit: camera.orbit(-delta.x * kOrbitRadiansPerPixel, delta.y * kOrbitRadiansPerPixel); break;
        case Drag::Pan: camera.pan(delta.x, delta.y, height); break;
        case Drag::Zoom: camera.zoom(std::exp(-(delta.x + delta.y) * 0.005f)); break;
        case Drag::None: break;
    }
    if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) && !ImGui::IsMouseDown(2)) {
        if (drag_ == Drag::Widget) doc.end_edit();
        if (drag_ == Drag::Manipulator) manipulator.end_drag(doc);
        if (drag_ == Drag::Box) finish_box(doc, view, mouse, width, height);
        drag_ = Drag::None;
    }
}

// Widget mode: a click on a widget selects it (Shift adds, Ctrl toggles) and, unless Ctrl
// toggled it, starts dragging the selection, with the widgets below it while children follow
// (a click on a selected widget keeps the group). A drag on empty space draws a selection box.
void ViewportInput::click_widgets(Document& doc, ViewState& view, glm::vec2 mouse, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    const WidgetSet& widgets = doc.widgets();
    const std::vector<int> under = widgets_under(widgets, doc.scene().bounds, view.camera, mouse, width, height);
    // A click again on the same spot takes the next widget there (a pivot under a joint).
    const bool again = glm::length(mouse - last_click_) <= 3.0f && under.size() > 1;
    const int hit = under.empty() ? -1 : again ? next_under(under, view.selected_widget) : under.front();
    last_click_ = mouse;
    const SelectMode mode = io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
    if (hit < 0) {
        drag_ = Drag::Box;
        box_start_ = mouse;
        box_mode_ = mode;
        return;
    }
    const bool keep_group = mode == SelectMode::Replace && is_widget_selected(view, widgets, hit);
    select_widget(view, widgets, hit, keep_group ? SelectMode::Add : mode);
    if (mode == SelectMode::Toggle) return;
    drag_ = Drag::Widget;
    shift_at_click_ = io.KeyShift;
    moving_ = widgets_to_move(widgets, selected_widgets(view, widgets), view.children_follow);
    anchor_ = widgets.widgets[hit].position;
    grab_offset_ = anchor_ - drag_position(doc.scene().mesh, view.camera, anchor_, mouse, width, height, false);
    doc.begin_edit();
}

// The name of the widget or control under the cursor, as a tooltip.
void ViewportInput::show_hover_name(const Document& doc, const ViewState& view, glm::vec2 mouse, int width, int height) const {
    if (doc.rig_mode()) {
        if (manipulator.hot_axis >= 0 || doc.paint_mode()) return;  // painting: the brush circle alone
        const std::vector<ControlLook> looks = control_looks(doc, view);
        const int c = pick_control(*doc.rig(), doc.rig_state(), view.camera, mouse, width, height, 8.0f, &looks);
        if (c >= 0) ImGui::SetTooltip("%s", doc.rig()->controls[c].name.c_str());
        return;
    }
    const std::vector<int> under = widgets_under(doc.widgets(), doc.scene().bounds, view.camera, mouse, width, height);
    if (under.empty()) return;
    const WidgetDef& d = doc.widgets().widgets[under.front()].def;
    if (under.size() == 1) ImGui::SetTooltip("%s%s", d.name.c_str(), d.pivot_only ? " (pivot)" : "");
    else ImGui::SetTooltip("%s%s\n%zu here: click again for the next", d.name.c_str(), d.pivot_only ? " (pivot)" : "", under.size());
}

// A box of a few pixels is a click on empty space: it clears the selection (unless Shift or Ctrl).
void ViewportInput::finish_box(Document& doc, ViewState& view, glm::vec2 mouse, int width, int height) {
    const glm::vec2 size = glm::abs(mouse - box_start_);
    if (std::max(size.x, size.y) > 3.0f) select_widgets_in_box(view, doc.widgets(), view.camera, box_start_, mouse, width, height, box_mode_);
    else select_widget(view, doc.widgets(), -1, box_mode_);
}

void ViewportInput::draw_box() const {
    if (drag_ != Drag::Box) return;
    const ImVec2 a(box_start_.x, box_start_.y), b = ImGui::GetIO().MousePos;
    ImGui::GetForegroundDrawList()->AddRectFilled(a, b, IM_COL32(255, 220, 40, 30));
    ImGui::GetForegroundDrawList()->AddRect(a, b, IM_COL32(255, 220, 40, 200));
}

// A click on a handle starts a drag; on a control selects it (Shift adds, Ctrl toggles); on
// empty space clears the selection (unless Shift or Ctrl is held).
void ViewportInput::click_rig(Document& doc, const ViewState& view, const Camera& camera, glm::vec2 mouse, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.KeyShift && !io.KeyCtrl && manipulator.begin_drag(doc, camera, mouse, width, height)) {
        drag_ = Drag::Manipulator;
        return;
    }
    const std::vector<ControlLook> looks = control_looks(doc, view);
    const int c = pick_control(*doc.rig(), doc.rig_state(), camera, mouse, width, height, 8.0f, &looks);
    const SelectMode mode = io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
    // Grabbing the inactive side of an IK/FK limb switches the limb to it, matched.
    if (c >= 0 && mode != SelectMode::Toggle && view.switch_on_grab) doc.grab_control(c, mode);
    else if (c >= 0 || mode == SelectMode::Replace) doc.select_control(c, mode);
}

void ViewportInput::set_mode(Document& doc, ManipulatorMode mode) {
    if (manipulator.mode == mode && mode != ManipulatorMode::Select)  // the same key again: local <-> world
        manipulator.space = manipulator.space == ManipulatorSpace::Local ? ManipulatorSpace::World : ManipulatorSpace::Local;
    manipulator.mode = mode;
    const char* names[] = {"Select", "Translate", "Rotate"};
    doc.show_status(std::string(names[int(mode)]) +
                    (mode == ManipulatorMode::Select ? "" : manipulator.space == ManipulatorSpace::Local ? " (local axes)" : " (world axes)"));
}

// Rig mode: W translate, E rotate, Q select (the key again switches local and world axes);
// arrows pick-walk; K switches IK/FK matched; R resets the selection (Shift: every control);
// M mirrors the pose; S sets a key on the selection; Escape clears the selection.
void ViewportInput::handle_rig_keys(Document& doc) {
    const ImGuiIO& io = ImGui::GetIO();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (pressed(GLFW_KEY_W)) set_mode(doc, ManipulatorMode::Translate);
    if (pressed(GLFW_KEY_E)) set_mode(doc, ManipulatorMode::Rotate);
    if (pressed(GLFW_KEY_Q)) set_mode(doc, ManipulatorMode::Select);
    // One step per press: the loop sleeps up to a quarter second between frames while nothing
    // happens, so a key repeat would overshoot on a slow tap.
    if (pressed(GLFW_KEY_UP)) doc.walk(WalkDirection::Up);
    if (pressed(GLFW_KEY_DOWN)) doc.walk(WalkDirection::Down);
    if (pressed(GLFW_KEY_LEFT)) doc.walk(WalkDirection::Left);
    if (pressed(GLFW_KEY_RIGHT)) doc.walk(WalkDirection::Right);
    if (pressed(GLFW_KEY_K)) doc.switch_ikfk();
    if (pressed(GLFW_KEY_R)) io.KeyShift ? doc.reset_all_controls() : doc.reset_selected_controls();
    if (pressed(GLFW_KEY_M)) doc.mirror_current_pose();
    if (pressed(GLFW_KEY_S) && !doc.paint_mode()) doc.key_selected();  // set key, as in Maya (ui/timeline_panel.h)
    if (pressed(GLFW_KEY_ESCAPE)) doc.select_control(-1);
}

void ViewportInput::handle_keys(Document& doc, ViewState& view) {
    const ImGuiIO& io = ImGui::GetIO();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (!doc.rig_mode() && handle_fit_keys(doc, view)) return;
    if (io.KeyCtrl) {
        if (pressed(GLFW_KEY_Z)) io.KeyShift ? doc.redo() : doc.undo();
        if (pressed(GLFW_KEY_Y)) doc.redo();
        if (pressed(GLFW_KEY_S)) {
            if (io.KeyShift || !doc.save()) view.request_save_as = true;
        }
        if (pressed(GLFW_KEY_O)) view.request_open = true;
        if (pressed(GLFW_KEY_Q)) view.request_quit = true;
        return;
    }
    if (pressed(GLFW_KEY_F) && !curve_view_hovered()) view.frame_selected(doc);
    if (pressed(GLFW_KEY_A) || pressed(GLFW_KEY_HOME)) view.frame_all(doc);
    if (pressed(GLFW_KEY_1) || pressed(GLFW_KEY_KP_1)) view.set_view(View::Front, doc);
    if (pressed(GLFW_KEY_3) || pressed(GLFW_KEY_KP_3)) view.set_view(View::Side, doc);
    if (pressed(GLFW_KEY_7) || pressed(GLFW_KEY_KP_7)) view.set_view(View::Top, doc);
    if (pressed(GLFW_KEY_5) || pressed(GLFW_KEY_KP_5)) view.set_view(View::Persp, doc);
    if (pressed(GLFW_KEY_X)) view.toggle_xray(doc);  // posing and fitting each keep their own
    if (doc.rig_mode()) {
        if (pressed(GLFW_KEY_P)) doc.set_paint_mode(!doc.paint_mode());  // Paint Weights (ui/paint_mode.h)
        if (doc.paint_mode()) view.paint.handle_keys(doc);
        handle_rig_keys(doc);
        if (pressed(GLFW_KEY_H)) {  // the posed mesh alone, and back
            view.show_controls = !view.show_controls;
            doc.show_status(view.show_controls ? "Controls shown" : "Controls hidden (H shows them)");
        }
        if (pressed(GLFW_KEY_O)) toggle_onion(doc, view.onion);  // the onion skin (ui/timeline_panel.h)
    } else {
        if (transform_.active()) {
            if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) transform_.finish(doc, true);
            if (pressed(GLFW_KEY_ESCAPE)) transform_.finish(doc, false);
            return;
        }
        if (pressed(GLFW_KEY_R)) transform_.begin(WidgetTransform::Mode::Rotate, doc, view, last_, width_, height_);
        if (pressed(GLFW_KEY_S)) transform_.begin(WidgetTransform::Mode::Scale, doc, view, last_, width_, height_);
        if (pressed(GLFW_KEY_M)) doc.mirror_now(Side::Left);
        if (pressed(GLFW_KEY_ESCAPE)) select_widget(view, doc.widgets(), -1, SelectMode::Replace);
        if (pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) {
            doc.remove_widgets(selected_widgets(view, doc.widgets()));
            select_widget(view, doc.widgets(), -1, SelectMode::Replace);
        }
    }
    if (pressed(GLFW_KEY_B)) doc.build_rig();
    if (pressed(GLFW_KEY_TAB)) {
        if (doc.rig_mode()) doc.edit_widgets();
        else doc.show_rig();
    }
}

}  // namespace rs
