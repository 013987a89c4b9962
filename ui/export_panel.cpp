#include "ui/export_panel.h"

#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace rs {

// The drawing; the logic is in core/document/document_export.cpp.

namespace {

// The ticked clips by name; every one is {"all"}, none an empty list (no animation).
std::vector<std::string> ticked_clips(const Document& doc, const ExportWindow& w) {
    std::vector<std::string> names;
    for (const Clip& clip : doc.clips())
        if (!w.unticked.count(clip.name)) names.push_back(clip.name);
    if (names.size() == doc.clips().size() && !names.empty()) return {"all"};
    return names;
}

ExportChoices choices_of(const Document& doc, const ExportWindow& w) {
    ExportChoices c;
    c.path = w.path;
    c.options.rest = w.rest;
    c.options.poses_as_animations = w.clips;
    if (w.animation_clips) c.options.clips = ticked_clips(doc, w);
    c.options.influences = w.influences;
    return c;
}

// Replans only when something it depends on changed (not every frame).
void refresh_plan(const Document& doc, ExportWindow& w) {
    std::string ticks;
    for (const std::string& name : ticked_clips(doc, w)) ticks += name + ",";
    const std::string key = std::string(w.path) + "|" + std::to_string(w.rest) + std::to_string(w.clips) + std::to_string(w.animation_clips) + std::to_string(w.influences) + ticks +
                            "|" + std::to_string(doc.revisions().rig) + "|" + std::to_string(doc.rig().has_value()) + "|" +
                            std::to_string(doc.weights().has_value()) + "|" + std::to_string(doc.scene().project.library.size()) + std::to_string(doc.scene().project.clips.size()) +
                            "|" + std::to_string(doc.rig_mode());
    if (key == w.key) return;
    w.key = key;
    w.report = plan_document_export(doc, choices_of(doc, w), &w.why);
}

// The format follows the typed path's extension; choosing one rewrites the extension.
void draw_format(ExportWindow& w) {
    static const char* const kExtensions[3] = {".glb", ".gltf", ".fbx"};
    static const char* const kLabels[3] = {"glTF binary", "glTF (one text file)", "FBX"};
    static const char* const kHooks[3] = {"radio:FormatGlb", "radio:FormatGltf", "radio:FormatFbx"};
    const std::string path = w.path;
    for (int i = 0; i < 3; ++i) {
        if (i) ImGui::SameLine();
        const bool chosen = path.ends_with(kExtensions[i]);
        if (ImGui::RadioButton(kLabels[i], chosen) && !chosen)
            std::snprintf(w.path, sizeof w.path, "%s", fs::path(path).replace_extension(kExtensions[i]).string().c_str());
        test_hook_item(kHooks[i]);
    }
}

// One tick box per clip under "Animation clips", all ticked at first.
void draw_clip_ticks(const Document& doc, ExportWindow& w) {
    if (!w.animation_clips || doc.clips().empty()) return;
    ImGui::Indent();
    for (const Clip& clip : doc.clips()) {
        bool ticked = !w.unticked.count(clip.name);
        const std::string label = clip.name + "  (" + std::to_string(clip.fps) + " fps, " + std::to_string(clip.start) +
                                  " to " + std::to_string(clip.end) + ")##tick" + clip.name;
        if (ImGui::Checkbox(label.c_str(), &ticked)) {
            if (ticked) w.unticked.erase(clip.name);
            else w.unticked.insert(clip.name);
        }
        test_hook_item("check:Clip:" + clip.name);
    }
    ImGui::Unindent();
}

void draw_report(const ExportReport& report) {
    for (const std::string& line : export_report_lines(report)) {
        const bool flag = line.starts_with("flag:");
        if (flag) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.75f, 0.3f, 1.0f));
        ImGui::TextWrapped("%s", line.c_str());
        if (flag) ImGui::PopStyleColor();
    }
}

}  // namespace

void draw_export_menu_items(const Document& doc, ExportWindow& w) {
    const bool clicked = ImGui::MenuItem("Export (glTF, FBX)...");
    test_hook_item("menu:ExportglTF");
    if (clicked) {
        w.open = true;
        w.key.clear();
        w.written.reset();
        if (w.path[0] == '\0') std::snprintf(w.path, sizeof w.path, "%s", default_export_path(doc).c_str());
    }
}

void draw_export_window(Document& doc, ExportWindow& w) {
    if (!w.open) return;
    // Within the display at every window size; the plan scrolls in the middle so the Export
    // button stays on screen however long it gets (clips listed, a small window).
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowSize(ImVec2(460, std::min(520.0f, display.y - 60.0f)), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(360.0f, display.x), std::min(240.0f, display.y)),
                                        ImVec2(std::max(display.x, 1.0f), std::max(display.y - 20.0f, 1.0f)));
    if (!ImGui::Begin("Export", &w.open)) {
        ImGui::End();
        return;
    }
    ImGui::InputText("File", w.path, sizeof w.path, ImGuiInputTextFlags_AutoSelectAll);
    draw_format(w);
    int pose = w.rest ? 1 : 0;
    ImGui::RadioButton("Current pose", &pose, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Rest pose", &pose, 1);
    w.rest = pose == 1;
    ImGui::Checkbox("Saved poses as animations", &w.clips);
    test_hook_item("check:PosesAsAnimations");
    ImGui::SameLine();
    ImGui::Checkbox("Animation clips", &w.animation_clips);  // each clip baked at its fps
    test_hook_item("check:AnimationClips");
    draw_clip_ticks(doc, w);
    ImGui::TextUnformatted("Influences per vertex:");
    ImGui::SameLine();
    ImGui::RadioButton("4", &w.influences, 4);
    ImGui::SameLine();
    ImGui::RadioButton("8", &w.influences, 8);
    ImGui::Separator();

    refresh_plan(doc, w);
    const float footer = ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().ItemSpacing.y;
    ImGui::BeginChild("plan", ImVec2(0, -footer), false);
    if (w.report) draw_report(*w.report);
    else ImGui::TextWrapped("%s", w.why.c_str());
    ImGui::EndChild();
    ImGui::Separator();
    const bool can = doc.rig().has_value() && is_export_path(w.path);
    if (!can) ImGui::BeginDisabled();
    const bool export_clicked = ImGui::Button("Export");
    test_hook_item("button:Export");
    if (export_clicked) {
        w.written = export_document(doc, choices_of(doc, w));
        w.key.clear();  // the weights may have been bound meanwhile
    }
    if (!can) ImGui::EndDisabled();
    if (w.written) {
        ImGui::SameLine();
        ImGui::Text("wrote %zu KiB", w.written->bytes / 1024);
    } else if (doc.status_is_error() && doc.status().starts_with("export failed")) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", doc.status().c_str());
    }
    ImGui::End();
}

}  // namespace rs
