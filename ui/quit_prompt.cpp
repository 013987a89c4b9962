#include "ui/quit_prompt.h"

#include "ui/test_hooks.h"

#include <imgui.h>

namespace rs {

namespace {
constexpr const char* kTitle = "Unsaved changes";
}

bool quit_prompt(Document& doc, ViewState& view, bool close_requested) {
    const bool asked = view.request_quit || close_requested;
    view.request_quit = false;
    if (asked && (!doc.dirty() || view.quit_prompt_open)) return true;  // nothing to lose, or asked twice
    if (asked) {
        view.quit_prompt_open = true;
        ImGui::OpenPopup(kTitle);
        doc.report("Unsaved changes: save before quitting? (Ctrl+Q again quits without saving)");
    }
    bool quit = false;
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        view.quit_prompt_open = false;
        return false;
    }
    const Scene& scene = doc.scene();
    ImGui::Text("Save the changes to %s before quitting?",
                (scene.project_path.empty() ? scene.project.mesh_path : scene.project_path).c_str());
    if (ImGui::Button("Save and quit")) quit = doc.save() || doc.save_as(doc.suggested_save_path());
    test_hook_item("button:SaveAndQuit");
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) quit = true;
    test_hook_item("button:QuitWithoutSaving");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
        view.quit_prompt_open = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return quit;
}

}  // namespace rs
