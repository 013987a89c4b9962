#include "ui/viewport_input.h"

#include "ui/control_picking.h"
#include "ui/widget_picking.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace rs {

void ViewportInput::update(Editor& editor, ViewportState& state, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureMouse || drag_ != Drag::None) handle_mouse(editor, width, height);
    if (!io.WantTextInput) handle_keys(editor, state);
}

void ViewportInput::handle_mouse(Editor& editor, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
    const glm::vec2 delta = mouse - last_;
    last_ = mouse;
    WidgetSet& widgets = editor.scene.project.widgets;

    if (drag_ == Drag::None) {
        if (io.MouseWheel != 0.0f) editor.camera.zoom(std::pow(0.88f, io.MouseWheel));
        if (io.KeyAlt) {  // Maya: Alt + left orbits, middle pans, right zooms
            if (ImGui::IsMouseClicked(0)) drag_ = Drag::Orbit;
            else if (ImGui::IsMouseClicked(2)) drag_ = Drag::Pan;
            else if (ImGui::IsMouseClicked(1)) drag_ = Drag::Zoom;
        } else if (editor.rig_mode && editor.rig) {
            if (!manipulator.dragging()) manipulator.hot_axis = manipulator.hit(editor, editor.camera, mouse, width, height);
            if (ImGui::IsMouseClicked(0)) click_rig(editor, mouse, width, height);
            else if (ImGui::IsMouseClicked(1)) drag_ = Drag::Orbit;
            else if (ImGui::IsMouseClicked(2)) drag_ = Drag::Pan;
        } else if (ImGui::IsMouseClicked(0)) {
            editor.selected = pick_widget(widgets, editor.scene.bounds, editor.camera, mouse, width, height);
            if (editor.selected >= 0) {
                drag_ = Drag::Widget;
                anchor_ = widgets.widgets[editor.selected].position;
                grab_offset_ = anchor_ - drag_position(editor.scene.mesh, editor.camera, anchor_, mouse, width, height, false);
                editor.begin_edit();
            }
        } else if (ImGui::IsMouseClicked(1)) {
            drag_ = Drag::Orbit;  // plain right button orbits, middle pans, wheel zooms
        } else if (ImGui::IsMouseClicked(2)) {
            drag_ = Drag::Pan;
        }
        return;
    }

    switch (drag_) {
        case Drag::Widget: {
            const bool snap = io.KeyShift;  // Shift: into the middle of the limb under the cursor
            glm::vec3 p = drag_position(editor.scene.mesh, editor.camera, anchor_, mouse, width, height, snap);
            if (!snap) p += grab_offset_;
            if (delta != glm::vec2(0.0f) || snap) editor.move_widget(editor.selected, p);
            break;
        }
        case Drag::Manipulator:
            if (delta != glm::vec2(0.0f)) manipulator.drag(editor, editor.camera, mouse, width, height);
            break;
        case Drag::Orbit: editor.camera.orbit(-delta.x * 0.008f, delta.y * 0.008f); break;
        case Drag::Pan: editor.camera.pan(delta.x, delta.y, height); break;
        case Drag::Zoom: editor.camera.zoom(std::exp(-(delta.x + delta.y) * 0.005f)); break;
        case Drag::None: break;
    }
    if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) && !ImGui::IsMouseDown(2)) {
        if (drag_ == Drag::Widget) editor.end_edit();
        if (drag_ == Drag::Manipulator) manipulator.end_drag(editor);
        drag_ = Drag::None;
    }
}

// A click on a handle starts a drag; on a control selects it (Shift adds, Ctrl toggles); on
// empty space clears the selection (unless Shift or Ctrl is held).
void ViewportInput::click_rig(Editor& editor, glm::vec2 mouse, int width, int height) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.KeyShift && !io.KeyCtrl && manipulator.begin_drag(editor, editor.camera, mouse, width, height)) {
        drag_ = Drag::Manipulator;
        return;
    }
    const int c = pick_control(*editor.rig, editor.rig_state, editor.camera, mouse, width, height);
    const SelectMode mode = io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
    if (c >= 0 || mode == SelectMode::Replace) editor.select_control(c, mode);
}

void ViewportInput::set_mode(Editor& editor, ManipulatorMode mode) {
    if (manipulator.mode == mode && mode != ManipulatorMode::Select)  // the same key again: local <-> world
        manipulator.space = manipulator.space == ManipulatorSpace::Local ? ManipulatorSpace::World : ManipulatorSpace::Local;
    manipulator.mode = mode;
    const char* names[] = {"Select", "Translate", "Rotate"};
    editor.status = std::string(names[int(mode)]) +
                    (mode == ManipulatorMode::Select ? "" : manipulator.space == ManipulatorSpace::Local ? " (local axes)" : " (world axes)");
}

// Rig mode: W translate, E rotate, Q select (the key again switches local and world axes);
// arrows pick-walk; K switches IK/FK matched; R resets the selection (Shift: every control);
// M mirrors the pose; Escape clears the selection.
void ViewportInput::handle_rig_keys(Editor& editor) {
    const ImGuiIO& io = ImGui::GetIO();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (pressed(GLFW_KEY_W)) set_mode(editor, ManipulatorMode::Translate);
    if (pressed(GLFW_KEY_E)) set_mode(editor, ManipulatorMode::Rotate);
    if (pressed(GLFW_KEY_Q)) set_mode(editor, ManipulatorMode::Select);
    // One step per press: the loop sleeps up to a quarter second between frames while nothing
    // happens, so a key repeat would overshoot on a slow tap.
    if (pressed(GLFW_KEY_UP)) editor.walk(WalkDirection::Up);
    if (pressed(GLFW_KEY_DOWN)) editor.walk(WalkDirection::Down);
    if (pressed(GLFW_KEY_LEFT)) editor.walk(WalkDirection::Left);
    if (pressed(GLFW_KEY_RIGHT)) editor.walk(WalkDirection::Right);
    if (pressed(GLFW_KEY_K)) editor.switch_ikfk();
    if (pressed(GLFW_KEY_R)) io.KeyShift ? editor.reset_all_controls() : editor.reset_selected_controls();
    if (pressed(GLFW_KEY_M)) editor.mirror_current_pose();
    if (pressed(GLFW_KEY_ESCAPE)) editor.select_control(-1);
}

void ViewportInput::handle_keys(Editor& editor, ViewportState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (io.KeyCtrl) {
        if (pressed(GLFW_KEY_Z)) io.KeyShift ? editor.redo() : editor.undo();
        if (pressed(GLFW_KEY_Y)) editor.redo();
        if (pressed(GLFW_KEY_S)) {
            if (io.KeyShift || !editor.save()) state.request_save_as = true;
        }
        if (pressed(GLFW_KEY_O)) state.request_open = true;
        if (pressed(GLFW_KEY_Q)) state.request_quit = true;
        return;
    }
    if (pressed(GLFW_KEY_F)) editor.frame_selected();
    if (pressed(GLFW_KEY_A) || pressed(GLFW_KEY_HOME)) editor.frame_all();
    if (pressed(GLFW_KEY_1) || pressed(GLFW_KEY_KP_1)) editor.set_view(View::Front);
    if (pressed(GLFW_KEY_3) || pressed(GLFW_KEY_KP_3)) editor.set_view(View::Side);
    if (pressed(GLFW_KEY_7) || pressed(GLFW_KEY_KP_7)) editor.set_view(View::Top);
    if (pressed(GLFW_KEY_5) || pressed(GLFW_KEY_KP_5)) editor.set_view(View::Persp);
    if (pressed(GLFW_KEY_X)) editor.scene.project.options.xray = !editor.scene.project.options.xray;
    if (editor.rig_mode && editor.rig) {
        handle_rig_keys(editor);
    } else {
        if (pressed(GLFW_KEY_M)) editor.mirror_now(Side::Left);
        if (pressed(GLFW_KEY_ESCAPE)) editor.selected = -1;
    }
    if (pressed(GLFW_KEY_B)) editor.build_rig();
    if (pressed(GLFW_KEY_TAB)) {
        if (editor.rig_mode) editor.edit_widgets();
        else if (editor.rig) {
            editor.rig_mode = true;
            editor.heat_changed = true;
            editor.pose_changed();
        }
    }
}

}  // namespace rs
