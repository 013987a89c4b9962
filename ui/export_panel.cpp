#include "ui/export_panel.h"

#include "ui/test_hooks.h"

#include "core/project/scene_rig.h"
#include "core/skin/rig_binding.h"

#include <imgui.h>

#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;

namespace rs {

namespace {

// Whether the widgets still give the rig that was built (a rebuild takes about a millisecond).
bool rig_matches_widgets(const Editor& editor) {
    try {
        const Skeleton now = build_scene_rig(editor.scene).result.rig.skeleton;
        const Skeleton& built = editor.rig->skeleton;
        if (now.joints.size() != built.joints.size()) return false;
        for (size_t j = 0; j < now.joints.size(); ++j)
            if (now.joints[j].name != built.joints[j].name || now.joints[j].rest != built.joints[j].rest) return false;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

// The background weights when they are ready for this rig with enough influences.
const SkinWeights* ready_weights(const Editor& editor, int influences) {
    if (!editor.weights || editor.weights->slots < influences || editor.weights->vertex_count() != editor.scene.mesh.vertex_count())
        return nullptr;
    return &*editor.weights;
}

std::string why_not(const Editor& editor, const ExportChoices& choices) {
    if (!editor.rig) return "Build the rig first (Build Rig or B).";
    if (!is_export_path(choices.path)) return "The file must end with .glb or .gltf.";
    if (!rig_matches_widgets(editor)) return "The widgets moved since the last build: build the rig again (B) to export them.";
    return "";
}

}  // namespace

std::string default_export_path(const Editor& editor) {
    const std::string base = editor.scene.project_path.empty() ? editor.scene.project.mesh_path : editor.scene.project_path;
    if (base.empty()) return "character_rigged.glb";
    fs::path p(base);
    std::string stem = p.stem().string();
    if (stem.size() > 4 && stem.ends_with(".rig")) stem.resize(stem.size() - 4);  // NAME.rig.json
    if (!stem.ends_with("_rigged")) stem += "_rigged";                             // not over the mesh itself
    return (p.parent_path() / (stem + ".glb")).string();
}

std::optional<ExportReport> plan_editor_export(const Editor& editor, const ExportChoices& choices, std::string* why) {
    std::string reason = why_not(editor, choices);
    const SkinWeights* weights = reason.empty() ? ready_weights(editor, choices.options.influences) : nullptr;
    if (reason.empty() && !weights)
        reason = editor.weights_job ? "The skin weights are still computing; Export computes them now instead (a moment)."
                                    : "Export binds the skin with " + std::to_string(choices.options.influences) + " influences first (a moment).";
    if (reason.empty()) {
        try {
            return plan_export(editor.scene, *editor.rig, editor.pose, *weights, choices.options, choices.path);
        } catch (const std::exception& e) {
            reason = e.what();
        }
    }
    if (why) *why = reason;
    return std::nullopt;
}

std::optional<ExportReport> export_editor(Editor& editor, const ExportChoices& choices) {
    const auto fail = [&](const std::string& message) -> std::optional<ExportReport> {
        editor.status = "export failed: " + message;
        editor.status_is_error = true;
        editor.messages.push_back(editor.status);
        return std::nullopt;
    };
    if (const std::string reason = why_not(editor, choices); !reason.empty()) return fail(reason);
    try {
        std::optional<SkinWeights> bound;
        const SkinWeights* weights = ready_weights(editor, choices.options.influences);
        if (!weights) {  // not ready, or fewer influences than chosen: bind now, on this thread
            WeightOptions w;
            w.max_influences = choices.options.influences;
            bound = bind_skin(editor.scene.mesh, editor.rig->skeleton, w);
            weights = &*bound;
        }
        const ExportReport report = export_scene(editor.scene, *editor.rig, editor.pose, *weights, choices.options, choices.path);
        for (const std::string& line : export_report_lines(report)) editor.messages.push_back("export: " + line);
        editor.status = "exported " + choices.path + " (" + std::to_string(report.bytes / 1024) + " KiB, " +
                        std::to_string(report.joints) + " joints" +
                        (report.flags.empty() ? "" : ", " + std::to_string(report.flags.size()) + " flags") + ")";
        editor.status_is_error = false;
        editor.messages.push_back(editor.status);
        return report;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

// ---- drawing ----------------------------------------------------------------------------------

namespace {

// The window's own choices (not application state) and its cached report.
struct ExportWindow {
    bool open = false;
    char path[1024] = "";
    bool rest = false, clips = false;
    int influences = 4;
    std::optional<ExportReport> report, written;  // the plan; the last export's report
    std::string why;
    std::string key;  // what the cached plan was made from
};

ExportWindow& window_state() {
    static ExportWindow w;
    return w;
}

ExportChoices choices_of(const ExportWindow& w) {
    ExportChoices c;
    c.path = w.path;
    c.options.rest = w.rest;
    c.options.poses_as_animations = w.clips;
    c.options.influences = w.influences;
    return c;
}

// Replans only when something it depends on changed (not every frame).
void refresh_plan(const Editor& editor, ExportWindow& w) {
    const std::string key = std::string(w.path) + "|" + std::to_string(w.rest) + std::to_string(w.clips) + std::to_string(w.influences) +
                            "|" + std::to_string(editor.rig_generation) + "|" + std::to_string(editor.rig.has_value()) + "|" +
                            std::to_string(editor.weights.has_value()) + "|" + std::to_string(editor.scene.project.library.size()) +
                            "|" + std::to_string(editor.rig_mode);
    if (key == w.key) return;
    w.key = key;
    w.report = plan_editor_export(editor, choices_of(w), &w.why);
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

void draw_export_menu_items(Editor& editor) {
    const bool clicked = ImGui::MenuItem("Export glTF...");
    test_hook_item("menu:ExportglTF");
    if (clicked) {
        ExportWindow& w = window_state();
        w.open = true;
        w.key.clear();
        w.written.reset();
        if (w.path[0] == '\0') std::snprintf(w.path, sizeof w.path, "%s", default_export_path(editor).c_str());
    }
}

void draw_export_window(Editor& editor) {
    ExportWindow& w = window_state();
    if (!w.open) return;
    ImGui::SetNextWindowSize(ImVec2(460, 0), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Export glTF", &w.open)) {
        ImGui::End();
        return;
    }
    ImGui::InputText("File", w.path, sizeof w.path);
    ImGui::TextDisabled(".glb (binary) or .gltf (one text file)");
    int pose = w.rest ? 1 : 0;
    ImGui::RadioButton("Current pose", &pose, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Rest pose", &pose, 1);
    w.rest = pose == 1;
    ImGui::Checkbox("Saved poses as animations", &w.clips);
    ImGui::TextUnformatted("Influences per vertex:");
    ImGui::SameLine();
    ImGui::RadioButton("4", &w.influences, 4);
    ImGui::SameLine();
    ImGui::RadioButton("8", &w.influences, 8);
    ImGui::Separator();

    refresh_plan(editor, w);
    if (w.report) draw_report(*w.report);
    else ImGui::TextWrapped("%s", w.why.c_str());
    ImGui::Separator();
    const bool can = editor.rig.has_value() && is_export_path(w.path);
    if (!can) ImGui::BeginDisabled();
    const bool export_clicked = ImGui::Button("Export");
    test_hook_item("button:Export");
    if (export_clicked) {
        w.written = export_editor(editor, choices_of(w));
        w.key.clear();  // the weights may have been bound meanwhile
    }
    if (!can) ImGui::EndDisabled();
    if (w.written) {
        ImGui::SameLine();
        ImGui::Text("wrote %zu KiB", w.written->bytes / 1024);
    } else if (editor.status_is_error && editor.status.starts_with("export failed")) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", editor.status.c_str());
    }
    ImGui::End();
}

}  // namespace rs
