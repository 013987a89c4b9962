#include "ui/panels.h"

#include "core/base/names.h"
#include "core/widgets/add_part.h"
#include "core/widgets/widget_template.h"
#include "ui/export_panel.h"
#include "ui/picker_panel.h"
#include "ui/rig_panels.h"
#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <map>

namespace rs {

void draw_main_menu(Editor& editor, ViewportState& state) {
    if (!ImGui::BeginMainMenuBar()) return;
    const bool file_open = ImGui::BeginMenu("File");
    test_hook_item("menu:File");
    if (file_open) {
        if (ImGui::MenuItem("Open...", "Ctrl+O")) state.request_open = true;
        if (ImGui::MenuItem("Save", "Ctrl+S") && !editor.save()) state.request_save_as = true;
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) state.request_save_as = true;
        ImGui::Separator();
        draw_export_menu_items(editor);
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) state.request_quit = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem("Undo", "Ctrl+Z")) editor.undo();
        if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z")) editor.redo();
        ImGui::Separator();
        if (ImGui::MenuItem("Mirror left to right", "M")) editor.mirror_now(Side::Left);
        if (ImGui::MenuItem("Mirror right to left")) editor.mirror_now(Side::Right);
        ImGui::EndMenu();
    }
    if (editor.rig_mode && editor.rig && ImGui::BeginMenu("Pose")) {
        if (ImGui::MenuItem("Reset selected", "R")) editor.reset_selected_controls();
        if (ImGui::MenuItem("Reset all", "Shift+R")) editor.reset_all_controls();
        if (ImGui::MenuItem("Mirror pose", "M")) editor.mirror_current_pose();
        if (ImGui::MenuItem("Switch IK/FK (matched)", "K")) editor.switch_ikfk();
        ImGui::Separator();
        if (ImGui::MenuItem("Import pose or project...")) state.request_import_pose = true;
        if (ImGui::MenuItem("Export pose...")) state.request_export_pose = true;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        ImGui::MenuItem("Picker", nullptr, &state.show_picker);
        ImGui::MenuItem("X-ray", "X", &editor.scene.project.options.xray);
        if (ImGui::MenuItem("Front", "1")) editor.set_view(View::Front);
        if (ImGui::MenuItem("Side", "3")) editor.set_view(View::Side);
        if (ImGui::MenuItem("Top", "7")) editor.set_view(View::Top);
        if (ImGui::MenuItem("Perspective", "5")) editor.set_view(View::Persp);
        if (ImGui::MenuItem("Frame all", "A")) editor.frame_all();
        if (ImGui::MenuItem("Frame selected", "F")) editor.frame_selected();
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

namespace {

void draw_mirror_options(Editor& editor) {
    WidgetSet& set = editor.scene.project.widgets;
    bool mirror = set.mirror.enabled;
    if (ImGui::Checkbox("Mirror left to right (live)", &mirror)) editor.set_mirror(mirror);
    ImGui::Checkbox("Keep centre widgets on X = 0", &set.mirror.centre_on_plane);
    if (ImGui::Button("Mirror now L > R")) editor.mirror_now(Side::Left);
    ImGui::SameLine();
    if (ImGui::Button("Mirror now R > L")) editor.mirror_now(Side::Right);
}

void draw_widget_list(Editor& editor) {
    WidgetSet& set = editor.scene.project.widgets;
    std::map<std::string, std::vector<int>> by_module;  // sorted by module name
    for (size_t i = 0; i < set.size(); ++i) by_module[set.widgets[i].def.module].push_back(int(i));
    ImGui::BeginChild("widget_list", ImVec2(0, -320), true);
    for (const auto& [module, members] : by_module) {
        if (!ImGui::TreeNodeEx(module.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
        for (int i : members) {
            const Widget& w = set.widgets[i];
            const std::string label = w.def.name + (w.def.pivot_only ? "  (pivot)" : "");
            if (ImGui::Selectable(label.c_str(), editor.selected == i)) editor.selected = i;
        }
        ImGui::TreePop();
    }
    ImGui::EndChild();
}

void draw_selected(Editor& editor) {
    WidgetSet& set = editor.scene.project.widgets;
    if (editor.selected < 0 || editor.selected >= int(set.size())) {
        ImGui::TextDisabled("Click a widget to select it.");
        return;
    }
    const Widget& w = set.widgets[editor.selected];
    ImGui::Text("%s", w.def.name.c_str());
    glm::vec3 p = w.position;
    const float speed = std::max(editor.scene.bounds.size().y, 1e-3f) * 0.002f;
    if (ImGui::DragFloat3("position", &p.x, speed, 0.0f, 0.0f, "%.4f")) {
        editor.begin_edit();
        editor.move_widget(editor.selected, p);
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) editor.end_edit();
}

void draw_add_part(Editor& editor) {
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
    ImGui::InputText("name tag", tag, sizeof tag);
    const WidgetSet& set = editor.scene.project.widgets;
    const bool has_parent = editor.selected >= 0 && editor.selected < int(set.size());
    if (!has_parent) ImGui::BeginDisabled();
    if (ImGui::Button("Add part under selected")) editor.add_part(parts[choice], set.widgets[editor.selected].def.name, tag);
    if (!has_parent) ImGui::EndDisabled();
}

}  // namespace

namespace {

// The guide checks next to the widgets they concern, each with its fix; a click selects it.
void draw_checks(Editor& editor) {
    if (editor.checks.empty()) {
        ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1.0f), "Guide checks: all clear");
        return;
    }
    if (!ImGui::CollapsingHeader(("Guide checks (" + std::to_string(editor.checks.size()) + ")").c_str(), ImGuiTreeNodeFlags_DefaultOpen))
        return;
    ImGui::BeginChild("checks", ImVec2(0, 110), true);
    for (size_t i = 0; i < editor.checks.size(); ++i) {
        const GuideIssue& g = editor.checks[i];
        const ImVec4 color = g.severity == GuideSeverity::Error ? ImVec4(1, 0.4f, 0.35f, 1) : ImVec4(1, 0.8f, 0.3f, 1);
        ImGui::PushStyleColor(ImGuiCol_Text, color);
        ImGui::PushID(int(i));
        if (ImGui::Selectable(g.message.c_str())) editor.selected = editor.scene.project.widgets.find(g.widget);
        ImGui::PopID();
        ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", g.fix.c_str());
    }
    ImGui::EndChild();
}

void draw_weights_status(Editor& editor) {
    if (editor.weights_job) {
        ImGui::ProgressBar(editor.weights_job->progress.load(), ImVec2(-70, 0), "skin weights");
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) editor.cancel_weights();
    } else if (editor.weights) {
        ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1.0f), "Skin weights: ready");
        bool dqs = editor.dual_quaternion;
        if (ImGui::Checkbox("Dual-quaternion skinning", &dqs)) {
            editor.dual_quaternion = dqs;
            editor.pose_changed();
            if (!dqs) {  // back to the GPU's linear blend over the rest mesh
                editor.skinned_positions = editor.scene.mesh.positions;
                editor.skinned_normals = editor.scene.mesh.normals;
                editor.vertices_changed = true;
            }
        }
    } else if (ImGui::Button("Compute skin weights")) {
        editor.start_weights();
    }
}

void draw_rig_summary(Editor& editor, bool show_picker) {
    const Rig& rig = *editor.rig;
    ImGui::Text("Rig: %zu joints, %zu controls", rig.skeleton.joints.size(), rig.controls.size());
    draw_weights_status(editor);
    draw_outliner(editor, show_picker ? 0.4f : 1.0f);
    if (!show_picker) return;
    ImGui::TextDisabled("PICKER");
    ImGui::BeginChild("picker", ImVec2(0, 0), true);
    draw_picker(editor);
    ImGui::EndChild();
}

}  // namespace

void draw_widget_panel(Editor& editor, const ViewportState& state) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y));
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, vp->WorkSize.y - 26.0f));
    ImGui::Begin("Widgets", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    if (editor.rig_mode && editor.rig) {
        if (ImGui::Button("Edit Widgets (Tab)", ImVec2(-1, 0))) editor.edit_widgets();
        if (ImGui::Button("Rebuild Rig (B)", ImVec2(-1, 0))) editor.build_rig();
        draw_rig_summary(editor, state.show_picker);
        ImGui::End();
        return;
    }
    if (ImGui::Button("Build Rig (B)", ImVec2(-1, 0))) editor.build_rig();
    ImGui::Text("Template: %s  (%zu widgets)", editor.scene.project.template_name.c_str(), editor.scene.project.widgets.size());
    draw_mirror_options(editor);
    ImGui::Separator();
    draw_widget_list(editor);
    draw_checks(editor);
    draw_selected(editor);
    ImGui::Separator();
    draw_add_part(editor);
    ImGui::End();
}

void draw_status_bar(const Editor& editor) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - 26.0f));
    ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, 26.0f));
    ImGui::Begin("##status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    const ImVec4 color = editor.status_is_error ? ImVec4(1.0f, 0.4f, 0.35f, 1.0f) : ImVec4(0.8f, 0.8f, 0.8f, 1.0f);
    ImGui::TextColored(color, "%s%s", editor.dirty ? "* " : "", editor.status.c_str());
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
        if (ImGui::InputText("##path", buffer, size, ImGuiInputTextFlags_EnterReturnsTrue)) confirmed = true;
        if (ImGui::Button("OK")) confirmed = true;
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        if (confirmed) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    return confirmed;
}
}  // namespace

void draw_file_dialogs(Editor& editor, ViewportState& state) {
    static char save_path[1024], open_path[1024], pose_in[1024], pose_out[1024];
    if (path_dialog("Import a pose file, or another character's project", state.request_import_pose, pose_in, sizeof pose_in, ""))
        editor.import_poses(pose_in);
    if (path_dialog("Export the pose as", state.request_export_pose, pose_out, sizeof pose_out, "pose.json"))
        editor.export_pose(pose_out);
    if (path_dialog("Save project as", state.request_save_as, save_path, sizeof save_path, editor.suggested_save_path()))
        editor.save_as(save_path);
    if (path_dialog("Open mesh or project", state.request_open, open_path, sizeof open_path, editor.scene.project.mesh_path))
        editor.open(open_path);
}

}  // namespace rs
