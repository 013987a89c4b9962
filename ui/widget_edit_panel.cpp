#include "ui/widget_edit_panel.h"

#include "ui/test_hooks.h"
#include "ui/widget_selection.h"

#include <imgui.h>

namespace rs {

void draw_widget_group_tools(Document& doc, ViewState& view) {
    ImGui::Checkbox("Children follow", &view.children_follow);
    test_hook_item("checkbox:ChildrenFollow");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("On: dragging a widget moves the widgets below it (a wrist carries its fingers).\n"
                          "Off: the dragged widget moves alone.");
    const std::vector<int> selection = selected_widgets(view, doc.widgets());
    ImGui::SameLine();
    ImGui::TextDisabled("%zu selected", selection.size());
    if (selection.empty()) ImGui::BeginDisabled();
    if (ImGui::Button("Remove selected and below (Del)")) {
        doc.remove_widgets(selection);
        select_widget(view, doc.widgets(), -1, SelectMode::Replace);
    }
    test_hook_item("button:RemoveWidgets");
    if (selection.empty()) ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Removes a part: the fingers of a hand, a tail, the ears (and the mirror side).\n"
                          "Add part below brings one back; Ctrl+Z undoes.");
}

}  // namespace rs
