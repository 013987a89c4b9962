#include "ui/teach_panel.h"

#include "core/teach/build_stages.h"
#include "core/teach/explain.h"
#include "render/teach_overlay.h"
#include "ui/test_hooks.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {

namespace {

// The IK numbers as one hook line, "X C stretch root.x root.y root.z", so a GUI test can follow
// them through a drag.
void hook_numbers(const Explanation& e) {
    if (!test_hooks_enabled()) return;
    std::string value = "none";
    if (!e.two_bone.empty()) {
        const TwoBoneIkReadout& r = e.two_bone[0];
        char text[160];
        std::snprintf(text, sizeof text, "%.5f %.5f %.5f %.5f %.5f %.5f", r.x, r.c, r.stretch, r.mid.x, r.mid.y, r.mid.z);
        value = text;
    }
    test_hook("teach-ik", value);
}

void switch_box(const char* label, bool& value, bool& changed) {
    bool on = value;
    if (ImGui::Checkbox(label, &on)) {
        value = on;
        changed = true;
    }
    test_hook_item(std::string("teach:") + label);
}

// The one-click build replayed stage by stage, forward and back, one sentence each.
void draw_build_playback(const Rig& rig, TeachView& teach) {
    ImGui::Separator();
    const std::vector<BuildStage> stages = build_stages(rig);
    const int n = int(stages.size());
    bool on = teach.playback_stage >= 0;
    if (ImGui::Checkbox("Build playback", &on)) teach.playback_stage = on ? 0 : -1;
    test_hook_item("teach:Buildplayback");
    if (!on || n == 0) return;
    teach.playback_stage = std::clamp(teach.playback_stage, 0, n - 1);
    ImGui::SameLine();
    if (ImGui::ArrowButton("back", ImGuiDir_Left)) teach.playback_stage = std::max(0, teach.playback_stage - 1);
    test_hook_item("teach:back");
    ImGui::SameLine();
    if (ImGui::ArrowButton("forward", ImGuiDir_Right)) teach.playback_stage = std::min(n - 1, teach.playback_stage + 1);
    test_hook_item("teach:forward");
    const BuildStage& s = stages[size_t(teach.playback_stage)];
    ImGui::SameLine();
    ImGui::Text("%d/%d %s", teach.playback_stage + 1, n, s.name.c_str());
    ImGui::TextWrapped("%s", s.sentence.c_str());
    test_hook("teach-stage", std::to_string(teach.playback_stage + 1) + " " + s.name);
}

}  // namespace

void apply_build_playback(const Document& doc, const TeachView& teach, std::vector<ControlLook>& looks) {
    if (!teach.open || teach.playback_stage < 0 || !doc.rig_mode()) return;
    const std::vector<BuildStage> stages = build_stages(*doc.rig());
    for (size_t k = size_t(teach.playback_stage) + 1; k < stages.size(); ++k)
        for (int c : stages[k].controls)
            if (size_t(c) < looks.size()) looks[size_t(c)] = ControlLook::Hidden;
}

void teach_keys(const Document& doc, TeachView& teach) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!doc.rig_mode() || io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
    if (ImGui::IsKeyPressed(GLFW_KEY_T, false)) teach.open = !teach.open;
    if (ImGui::IsKeyPressed(GLFW_KEY_G, false)) teach.graph_open = !teach.graph_open;
}

void draw_teach_panel(Document& doc, TeachView& teach) {
    if (!teach.open || !doc.rig_mode()) return;
    // At the top left of the viewport, beside the widget panel.
    // Its height follows what it says (so the switches below never fall outside it).
    ImGui::SetNextWindowSizeConstraints(ImVec2(380, 0), ImVec2(380, ImGui::GetIO().DisplaySize.y - 60));
    ImGui::SetNextWindowPos(ImVec2(318, 28), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Explain (T)", &teach.open, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    const Rig& rig = *doc.rig();
    const int control = doc.active_control();
    if (control < 0) {
        ImGui::TextWrapped("Select a control to see what it drives and how, with its live numbers.");
        hook_numbers(Explanation{});
    } else {
        const Explanation e = explain_control(rig, doc.pose(), doc.rig_state(), control, doc.teach_options());
        ImGui::TextUnformatted(e.title.c_str());
        ImGui::Separator();
        ImGui::TextWrapped("%s", e.text.c_str());
        ImGui::Separator();
        for (const std::string& line : explanation_lines(rig, e)) ImGui::TextWrapped("%s", line.c_str());
        hook_numbers(e);
    }
    ImGui::Separator();
    ImGui::TextWrapped("Switch off, to see what it is for (teaching only, never saved):");
    TeachSwitches s = doc.teach_switches();
    bool changed = false;
    switch_box("Pole vector", s.pole, changed);
    ImGui::SameLine();
    switch_box("Stretch", s.stretch, changed);
    ImGui::SameLine();
    switch_box("Twist joints", s.twist, changed);
    switch_box("Foot roll", s.foot_roll, changed);
    ImGui::SameLine();
    switch_box("Spline IK", s.spline, changed);
    if (changed) doc.set_teach_switches(s);
    if (ImGui::Button("Rig graph (G)")) teach.graph_open = !teach.graph_open;
    draw_build_playback(rig, teach);
    ImGui::End();
}

void teach_overlay(const Document& doc, const TeachView& teach, const Camera& camera, int height,
                   std::vector<OverlayLine>& out) {
    if (!(teach.open || teach.graph_open) || !doc.rig_mode()) return;
    const Rig& rig = *doc.rig();
    const float size = 0.2f * rig.height;  // the driven curves' plots, readable with the whole character in view
    std::vector<OverlayLine> lines;  // drawn first, so the manipulator's handles stay on top
    if (teach.open && doc.active_control() >= 0) {
        const Explanation e = explain_control(rig, doc.pose(), doc.rig_state(), doc.active_control(), doc.teach_options());
        teach_overlay_lines(rig, doc.rig_state(), e, camera, height, size, lines);
    }
    if (teach.highlight_node >= 0 && size_t(teach.highlight_node) < rig.nodes.size()) {
        const glm::mat4 view = camera.view_matrix();
        const glm::vec3 u(view[0][0], view[1][0], view[2][0]), v(view[0][1], view[1][1], view[2][1]);
        const glm::vec3 p(doc.rig_state().world[size_t(teach.highlight_node)][3]);
        for (int i = 0; i < 24; ++i) {
            const float a0 = 6.2831853f * float(i) / 24.0f, a1 = 6.2831853f * float(i + 1) / 24.0f;
            lines.push_back({p + 0.15f * size * (std::cos(a0) * u + std::sin(a0) * v),
                           p + 0.15f * size * (std::cos(a1) * u + std::sin(a1) * v), kTeachMarkColor});
        }
    }
    out.insert(out.begin(), lines.begin(), lines.end());
}

}  // namespace rs
