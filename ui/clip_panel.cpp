// The clip menu (see clip_panel.h).
#include "ui/clip_panel.h"

#include "ui/test_hooks.h"

#include <imgui.h>

#include <cstdio>
#include <string>

namespace rs {
namespace {

constexpr const char* kRefused = "Clip name: ";  // how the menu knows the status line is its own

// The typed name checked first, so the menu can say why it refuses it.
bool name_allowed(Document& doc, const char* name, int index) {
    const std::string problem = doc.clip_name_problem(name, index);
    if (problem.empty()) return true;
    doc.report(kRefused + problem, true);
    return false;
}

}  // namespace

void draw_clip_menu(Document& doc, char* name, size_t name_size) {
    const int current = doc.clip() ? doc.current_clip() : -1;
    if (ImGui::IsWindowAppearing() && current >= 0)  // the combo opened: the current name, to edit
        std::snprintf(name, name_size, "%s", doc.clips()[current].name.c_str());
    ImGui::Separator();
    ImGui::SetNextItemWidth(180.0f);
    ImGui::InputText("##clipname", name, name_size, ImGuiInputTextFlags_AutoSelectAll);
    test_hook_item("field:ClipName");
    if (ImGui::Button("New") && name_allowed(doc, name, -1)) doc.add_clip(name);
    test_hook_item("button:NewClip");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A new clip with this name (24 fps, 1 to 24)");
    if (current < 0) ImGui::BeginDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Rename") && name_allowed(doc, name, current)) doc.rename_clip(current, name);
    test_hook_item("button:RenameClip");
    ImGui::SameLine();
    if (ImGui::Button("Duplicate")) doc.duplicate_clip(current);
    test_hook_item("button:DuplicateClip");
    ImGui::SameLine();
    if (ImGui::Button("Delete")) doc.remove_clip(current);
    test_hook_item("button:DeleteClip");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Deletes the current clip and its keys (Ctrl+Z brings it back)");
    if (current < 0) ImGui::EndDisabled();
    if (doc.status_is_error() && doc.status().starts_with(kRefused))
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", doc.status().c_str() + std::char_traits<char>::length(kRefused));
}

}  // namespace rs
