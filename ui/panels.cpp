#include "ui/panels.h"

#include "core/base/names.h"
#include "core/widgets/add_part.h"
#include "core/widgets/widget_template.h"
#include "ui/export_panel.h"
#include "ui/fit_panel.h"
#include "ui/picker_panel.h"
#include "ui/rig_panels.h"
#include "ui/test_hooks.h"
#include "ui/widget_edit_panel.h"
#include "ui/widget_selection.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <map>

namespace rs {

namespace {
// Esc closes an open menu: ImGui 1.86 does so only with keyboard navigation on. Modal dialogs
// handle Esc themselves.
void close_menus_on_escape() {
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    if (g.OpenPopupStack.empty() || !ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) return;
    const ImGuiWindow* top = g.OpenPopupStack[0].Window;
    if (top && (top->Flags & ImGuiWindowFlags_Modal)) return;
    ImGui::ClosePopupToLevel(0, true);
}
}  // namespace

void draw_main_menu(Document& doc, ViewState& view) {
    close_menus_on_escape();
    test_hook("popups", std::to_string(ImGui::GetCurrentContext()->OpenPopupStack.Size));
    if (!ImGui::BeginMainMenuBar()) return;
    const bool file_open = ImGui::BeginMenu("File");
    test_hook_item("menu:File");
    if (file_open) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) view.request_open = true;
        if (ImGui::MenuItem("Save", "Ctrl+S") && !doc.save()) view.request_save_as = true;
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) view.request_save_as = true;
        ImGui::Separator();
        draw_export_menu_items(doc, view.export_window);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) view.request_quit = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z")) doc.undo();
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z")) doc.redo();
        ImGui::Separator();
        if (ImGui::MenuItem("Mirror left to right", "M")) doc.mirror_now(Side::Left);
        if (ImGui::MenuItem("Mirror right to left")) doc.mirror_now(Side::Right);
        draw_fit_menu_items(doc, view);
        ImGui::EndMenu();
    }
    if (doc.rig_mode() && ImGui::BeginMenu("Pose")) {
        if (ImGui::MenuItem("Reset selected", "R")) doc.reset_selected_controls();
        if (ImGui::MenuItem("Reset all", "Shift+R")) doc.reset_all_controls();
        if (ImGui::MenuItem("Mirror pose", "M")) doc.mirror_current_pose();
        if (ImGui::MenuItem("Switch IK/FK (matched)", "K")) doc.switch_ikfk();
        ImGui::Separator();
        if (ImGui::MenuItem("Import pose or project...")) view.request_import_pose = true;
        if (ImGui::MenuItem("Export pose...")) view.request_export_pose = true;
        ImGui::EndMenu();
    }
    const bool view_open = ImGui::BeginMenu("View");
    test_hook_item("menu:View");
    if (view_open) {
        ImGui::MenuItem("Picker", nullptr, &view.show_picker);
        ImGui::MenuItem("Controls", "H", &view.show_controls);
        ImGui::MenuItem("Hide inactive IK/FK controls", nullptr, &view.hide_inactive);
        ImGui::MenuItem("Grabbing an inactive control switches IK/FK", nullptr, &view.switch_on_grab);
        if (ImGui::MenuItem("X-ray", "X", view.xray(doc))) view.toggle_xray(doc);  // each mode its own
        ImGui::MenuItem("Materials", nullptr, &view.show_materials);
        test_hook_item("menu:Materials");
        ImGui::MenuItem("Teaching view: Explain", "T", &view.teach.open, doc.rig_mode());
        ImGui::MenuItem("Teaching view: Rig graph", "G", &view.teach.graph_open, doc.rig_mode());
        if (ImGui::MenuItem("Front", "1")) view.set_view(View::Front, doc);
        if (ImGui::MenuItem("Side", "3")) view.set_view(View::Side, doc);
        if (ImGui::MenuItem("Top", "7")) view.set_view(View::Top, doc);
        if (ImGui::MenuItem("Perspective", "5")) view.set_view(View::Persp, doc);
        if (ImGui::MenuItem("Frame all", "A")) view.frame_all(doc);
        if (ImGui::MenuItem("Frame selected", "F")) view.frame_selected(doc);
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

namespace {

void draw_mirror_options(Document& doc) {
    const WidgetSet& set = doc.widgets();
    bool mirror = set.mirror.enabled, centre = set.mirror.centre_on_plane;
    if (ImGui::Checkbox("Mirror left to right (live)", &mirror)) doc.set_mirror(mirror);
    if (ImGui::Checkbox("Keep centre widgets on X = 0", &centre)) doc.set_centre_on_plane(centre);
    if (ImGui::Button("Mirror now L > R")) doc.mirror_now(Side::Left);
    ImGui::SameLine();
    if (ImGui::Button("Mirror now R > L")) doc.mirror_now(Side::Right);
}

void draw_widget_list(const Document& doc, ViewState& view) {
    const WidgetSet& set = doc.widgets();
    std::map<std::string, std::vector<int>> by_module;  // sorted by module name
    for (size_t i = 0; i < set.size(); ++i) by_module[set.widgets[i].def.module].push_back(int(i));
    ImGui::BeginChild("widget_list", ImVec2(0, -320), true);
    for (const auto& [module, members] : by_module) {
        if (!ImGui::TreeNodeEx(module.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
        for (int i : members) {
            const Widget& w = set.widgets[i];
            const std::string label = w.def.name + (w.def.pivot_only ? "  (pivot)" : "") + (w.locked ? "  [locked]" : "");
            if (ImGui::Selectable(label.c_str(), is_widget_selected(view, set, i))) {
                const ImGuiIO& io = ImGui::GetIO();
                select_widget(view, set, i, io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace);
            }
        }
        ImGui::TreePop();
    }
    ImGui::EndChild();
}

void draw_selected(Document& doc, const ViewState& view) {
    const WidgetSet& set = doc.widgets();
    if (view.selected_widget < 0 || view.selected_widget >= int(set.size())) {
        ImGui::TextDisabled("Click a widget to select it.");
        return;
    }
    const Widget& w = set.widgets[view.selected_widget];
    ImGui::Text("%s", w.def.name.c_str());
    glm::vec3 p = w.position;
    const float speed = std::max(doc.scene().bounds.size().y, 1e-3f) * 0.002f;
    if (ImGui::DragFloat3("position", &p.x, speed, 0.0f, 0.0f, "%.4f")) {
        doc.begin_edit();
        doc.move_widget(view.selected_widget, p);
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) doc.end_edit();
}

void draw_add_part(Document& doc, const ViewState& view) {
    static int choice = 0;
    static char tag[32] = "extra";
    // The bundled part templates, read once: adding a module's template adds it here.
    static const std::vector<std::string> parts = list_part_templates();
    if (parts.empty()) return;
    choice = std::clamp(choice, 0, int(parts.size()) - 1);
    ImGui::Combo("part", &choice, [](void* data, int i, const char** out) {
        *out = (*static_cast<const std::vector<std::string>*>(data))[size_t(i)].c_str();
        return true;
    }, const_cast<std::vector<std::string>*>(&parts), int(parts.size()));
    ImGui::InputText("name tag", tag, sizeof tag, ImGuiInputTextFlags_AutoSelectAll);
    const WidgetSet& set = doc.widgets();
    const bool has_parent = view.selected_widget >= 0 && view.selected_widget < int(set.size());
    if (!has_parent) ImGui::BeginDisabled();
    if (ImGui::Button("Add part under selected")) doc.add_part(parts[choice], set.widgets[view.selected_widget].def.name, tag);
    if (!has_parent) ImGui::EndDisabled();
}

}  // namespace

namespace {

// The guide checks next to the widgets they concern, each with its fix; a click selects it.
void draw_checks(const Document& doc, ViewState& view) {
    if (doc.checks().empty()) {
        ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1.0f), "Guide checks: all clear");
        return;
    }
    if (!ImGui::CollapsingHeader(("Guide checks (" + std::to_string(doc.checks().size()) + ")").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        return;
    ImGui::BeginChild("checks", ImVec2(0, 110), true);
    for (size_t i = 0; i < doc.checks().size(); ++i) {
        const GuideIssue& g = doc.checks()[i];
        const ImVec4 color = g.severity == GuideSeverity::Error ? ImVec4(1, 0.4f, 0.35f, 1) : ImVec4(1, 0.8f, 0.3f, 1);
        ImGui::PushStyleColor(ImGuiCol_Text, color);
        // Wrapped to the panel: a long message is read whole, not cut off; a click selects.
        ImGui::TextWrapped("%s", g.message.c_str());
        ImGui::PopStyleColor();
        if (ImGui::IsItemClicked()) view.selected_widget = doc.widgets().find(g.widget);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", g.fix.c_str());
    }
    ImGui::EndChild();
}

void draw_weights_status(Document& doc) {
    if (const WeightsJob* job = doc.weights_job()) {
        ImGui::ProgressBar(job->progress(), ImVec2(-70, 0), "skin weights");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) doc.cancel_weights();
    } else if (doc.weights()) {
        ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1.0f), "Skin weights: ready");
        bool dqs = doc.dual_quaternion();
        if (ImGui::Checkbox("Dual-quaternion skinning", &dqs)) doc.set_dual_quaternion(dqs);
    } else if (ImGui::Button("Compute skin weights")) {
        doc.start_weights();
    }
}

void draw_rig_summary(Document& doc, ViewState& view) {
    const Rig& rig = *doc.rig();
    ImGui::Text("Rig: %zu joints, %zu controls", rig.skeleton.joints.size(), rig.controls.size());
    draw_weights_status(doc);
    draw_outliner(doc, view.show_picker ? 0.4f : 1.0f);
    if (!view.show_picker) return;
    ImGui::TextDisabled("PICKER");
    ImGui::BeginChild("picker", ImVec2(0, 0), true);
    draw_picker(doc, view);
    ImGui::EndChild();
}

}  // namespace

void draw_widget_panel(Document& doc, ViewState& view) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, vp->WorkSize.y - 26.0f));
    ImGui::Begin("Widgets", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (doc.rig_mode()) {
        if (ImGui::Button("Edit Widgets (Tab)", ImVec2(-1, 0))) doc.edit_widgets();
        if (ImGui::Button("Rebuild Rig (B)", ImVec2(-1, 0))) doc.build_rig();
        draw_rig_summary(doc, view);
        ImGui::End();
        return;
    }
    if (ImGui::Button("Build Rig (B)", ImVec2(-1, 0))) doc.build_rig();
    ImGui::Text("Template: %s  (%zu widgets)", doc.scene().project.template_name.c_str(), doc.widgets().size());
    draw_fit_panel(doc, view);
    draw_mirror_options(doc);
    ImGui::Separator();
    draw_widget_list(doc, view);
    draw_checks(doc, view);
    draw_selected(doc, view);
    draw_widget_group_tools(doc, view);
    ImGui::Separator();
    draw_add_part(doc, view);
    ImGui::End();
}

void draw_status_bar(const Document& doc) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - 26.0f));
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, 26.0f));
    ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    const ImVec4 color = doc.status_is_error() ? ImVec4(1.0f, 0.4f, 0.35f, 1.0f) : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
    ImGui::TextColored(color, "%s%s", doc.dirty() ? "* " : "", doc.status().c_str());
    ImGui::End();
}

namespace {
// One modal with a path field, used for Open and Save As. Enter confirms, Escape cancels.
bool path_dialog(const char* title, bool& request, char* buffer, size_t size, const std::string& initial) {
    if (request) {
        std::strncpy(buffer, initial.c_str(), size - 1);
        buffer[size - 1] = '\0';
        ImGui::OpenPopup(title);
        request = false;
    }
    bool confirmed = false;
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        ImGui::SetNextItemWidth(520.0f);
        if (ImGui::InputText("##path", buffer, size, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) confirmed = true;
        if (ImGui::Button("OK")) confirmed = true;
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        if (confirmed) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    return confirmed;
}
}  // namespace

void draw_file_dialogs(Document& doc, ViewState& view) {
    if (path_dialog("Import a pose file, or another character's project", view.request_import_pose, view.pose_in, sizeof view.pose_in, ""))
        doc.import_poses(view.pose_in);
    if (path_dialog("Export the pose as", view.request_export_pose, view.pose_out, sizeof view.pose_out, "pose.json"))
        doc.export_pose(view.pose_out);
    if (path_dialog("Save project as", view.request_save_as, view.save_path, sizeof view.save_path, doc.suggested_save_path()))
        doc.save_as(view.save_path);
    if (path_dialog("Open mesh or project", view.request_open, view.open_path, sizeof view.open_path, doc.scene().project.mesh_path))
        doc.open(view.open_path);
}

}  // namespace rs
