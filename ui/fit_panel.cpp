#include "ui/fit_panel.h"

#include "core/document/document_fit.h"
#include "core/fit/upright.h"
#include "core/io/mesh_load.h"
#include "ui/test_hooks.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <string>

namespace rs {

namespace {

const ImVec4 kAmber(1.0f, 0.62f, 0.05f, 1.0f);

bool has_selection(const Document& doc, const ViewState& view) {
    return view.selected_widget >= 0 && view.selected_widget < int(doc.widgets().size());
}

void toggle_markers(Document& doc, ViewState& view) {
    if (view.markers.active()) view.markers.cancel();
    else view.markers.start(doc);
}

void draw_marker_mode(Document& doc, ViewState& view) {
    ImGui::TextColored(ImVec4(0.15f, 0.95f, 0.45f, 1.0f), "Markers: drag them onto the body");
    for (const Marker& m : view.markers.markers())
        if (m.widget.rfind("R_", 0) != 0) ImGui::BulletText("%s", m.label.c_str());
    if (ImGui::Button("Apply markers (Enter)")) view.markers.apply(doc);
    test_hook_item("button:ApplyMarkers");
    ImGui::SameLine();
    if (ImGui::Button("Cancel (Esc)")) view.markers.cancel();
}

void draw_locks(Document& doc, ViewState& view) {
    const WidgetSet& set = doc.widgets();
    const int locked = locked_count(set);
    ImGui::Text("Locked (placed by you): %d", locked);
    if (locked == 0) ImGui::BeginDisabled();
    if (ImGui::SmallButton("Unlock all")) unlock_all(doc);
    if (locked == 0) ImGui::EndDisabled();
    if (!has_selection(doc, view)) return;
    const bool is_locked = set.widgets[view.selected_widget].locked;
    ImGui::SameLine();
    if (ImGui::SmallButton(is_locked ? "Unlock selected" : "Lock selected")) set_widget_locked(doc, view.selected_widget, !is_locked);
    test_hook_item("button:LockSelected");
}

// The least sure widgets of the last fit; a click selects and frames one.
void draw_confidence(const Document& doc, ViewState& view) {
    const FitReport& fit = doc.scene().fit;
    if (!fit.fitted) {
        for (const std::string& n : fit.notes)
            if (n.rfind("fit skipped", 0) == 0) ImGui::TextColored(kAmber, "%s", n.c_str());
        if (fit.notes.empty()) ImGui::TextDisabled("No fit measured yet: Auto-fit measures it.");
        return;
    }
    ImGui::Text("Least sure:");
    ImGui::SameLine();
    ImGui::Checkbox("ring them in the view", &view.show_confidence);
    test_hook_item("checkbox:Rings");
    for (const auto& [i, c] : least_sure_widgets(doc, 5)) {
        const std::string label = doc.widgets().widgets[i].def.name + "  " + std::to_string(int(c * 100.0f + 0.5f)) + "%";
        ImGui::PushStyleColor(ImGuiCol_Text, c < kLowConfidence ? kAmber : ImVec4(0.8f, 0.8f, 0.8f, 1.0f));
        if (ImGui::Selectable(label.c_str(), view.selected_widget == i)) {
            view.selected_widget = i;
            view.frame_selected(doc);
        }
        ImGui::PopStyleColor();
        test_hook_item("confidence:" + doc.widgets().widgets[i].def.name);
    }
}

// Turning the character about up, for a mesh whose facing was read wrongly (the template is
// placed and fitted again). Says how far it is turned from the file (the quarters and any yaw
// that squared it), and why when the shape said so.
void draw_turn(Document& doc) {
    ImGui::TextUnformatted("Turn:");
    struct Turn {
        const char *label, *hook, *tip;
        int quarters;  // to the character's left
    };
    for (const Turn& t : {Turn{"Left", "button:TurnLeft", "Turn the character 90 degrees to its left and fit the template again", 1},
                          Turn{"Right", "button:TurnRight", "Turn the character 90 degrees to its right and fit the template again", 3},
                          Turn{"Around", "button:TurnAround", "Turn the character 180 degrees and fit the template again", 2}}) {
        ImGui::SameLine();
        if (ImGui::SmallButton(t.label)) doc.turn_character(t.quarters);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.tip);
        test_hook_item(t.hook);
    }
    // The quarters and the yaw that put a character modelled off the axes square, as one angle.
    const Project& p = doc.scene().project;
    if (p.turn == 0 && p.yaw == 0.0f) return;
    ImGui::TextDisabled("turned %g degrees from the file", double(90.0f * float(p.turn) + p.yaw));
    if (!ImGui::IsItemHovered()) return;
    std::string why;  // built only while hovered, not every frame
    for (const std::string& n : doc.scene().fit.notes)
        if (n.rfind("turned ", 0) == 0) why += (why.empty() ? "" : "\n") + n;
    if (!why.empty()) ImGui::SetTooltip("%s", why.c_str());
}

// Reading the file another way up, for a mesh from a file with no up axis of its own (OBJ,
// PLY, OFF, STL), whose up RigStudio guessed from its shape (core/fit/upright.h): +Y, or +Z
// with front -Y as Blender writes them. Says the axes read when they are not the default.
void draw_up(Document& doc) {
    const Axes& axes = doc.scene().project.axes;
    if (lacks_up_axis(doc.scene().project.mesh_path)) {
        ImGui::TextUnformatted("Up:");
        struct Up {
            const char *label, *hook, *tip;
            Axes axes;
        };
        for (const Up& u : {Up{"+Y", "radio:UpY", "Read the file +Y up, find its front and fit the template again", Axes{}},
                            Up{"+Z", "radio:UpZ", "Read the file +Z up (front -Y, as Blender writes it), find its front and fit the template again",
                               z_up_axes()}}) {
            ImGui::SameLine();
            const bool current = axes.up == u.axes.up && axes.front == u.axes.front;
            if (ImGui::RadioButton(u.label, current) && !current) doc.reread_character(u.axes);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", u.tip);
            test_hook_item(u.hook);
        }
        for (const std::string& n : doc.scene().fit.notes)
            if (n.rfind("read +Z up", 0) == 0 && n.find(" by hand") == std::string::npos) {
                ImGui::SameLine();
                ImGui::TextDisabled("(from its legs)");
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", n.c_str());
            }
    }
    if (axes.up != "+Y" || axes.front != "+Z") ImGui::TextDisabled("read %s up, front %s", axes.up.c_str(), axes.front.c_str());
}

}  // namespace

void draw_fit_panel(Document& doc, ViewState& view) {
    if (!ImGui::CollapsingHeader("Fit", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (view.markers.active()) return draw_marker_mode(doc, view);
    if (ImGui::Button("Auto-fit (Ctrl+F)")) auto_fit(doc);
    test_hook_item("button:Auto-fit");
    ImGui::SameLine();
    const bool selected = has_selection(doc, view);
    if (!selected) ImGui::BeginDisabled();
    if (ImGui::Button("Fit chain")) fit_chain(doc, view.selected_widget);
    if (!selected) ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Markers")) toggle_markers(doc, view);
    draw_turn(doc);
    draw_up(doc);
    draw_locks(doc, view);
    draw_confidence(doc, view);
}

void draw_fit_menu_items(Document& doc, ViewState& view) {
    if (doc.rig_mode()) return;
    ImGui::Separator();
    if (ImGui::MenuItem("Auto-fit", "Ctrl+F")) auto_fit(doc);
    if (ImGui::MenuItem("Fit chain to selected end", "Ctrl+Shift+F", false, has_selection(doc, view))) fit_chain(doc, view.selected_widget);
    if (ImGui::MenuItem("Markers", "Ctrl+L", view.markers.active())) toggle_markers(doc, view);
    if (ImGui::MenuItem("Unlock all widgets")) unlock_all(doc);
}

bool handle_fit_keys(Document& doc, ViewState& view) {
    const ImGuiIO& io = ImGui::GetIO();
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (view.markers.active()) {
        if (pressed(GLFW_KEY_ENTER) || pressed(GLFW_KEY_KP_ENTER)) view.markers.apply(doc);
        else if (pressed(GLFW_KEY_ESCAPE)) view.markers.cancel();
        else if (!(io.KeyCtrl && pressed(GLFW_KEY_L))) return false;
        else view.markers.cancel();
        return true;
    }
    if (!io.KeyCtrl) return false;
    if (pressed(GLFW_KEY_F)) {
        if (io.KeyShift) fit_chain(doc, view.selected_widget);
        else auto_fit(doc);
        return true;
    }
    if (pressed(GLFW_KEY_L)) {
        view.markers.start(doc);
        return true;
    }
    return false;
}

WidgetMarks fit_marks(const Document& doc, const ViewState& view) {
    WidgetMarks marks;
    if (doc.rig_mode()) return marks;
    if (view.show_confidence)
        for (int i : low_confidence_widgets(doc)) marks.low_confidence.push_back(doc.widgets().widgets[i].position);
    for (const Marker& m : view.markers.markers()) marks.markers.push_back(m.position);
    marks.active_marker = view.markers.dragged();
    return marks;
}

}  // namespace rs
