#include "ui/rig_panels.h"

#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

SelectMode click_mode() {
    const ImGuiIO& io = ImGui::GetIO();
    return io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
}

bool is_selected(const Editor& editor, int control) {
    return std::find(editor.control_selection.begin(), editor.control_selection.end(), control) != editor.control_selection.end();
}


// One channel-box number. The widget edits a copy, so the undo step begins before the value
// changes; a drag or a typed value is one step. `apply` sets the value on every selected
// control that has the channel, as Maya's channel box does.
template <class Widget, class Apply>
void pose_field(Editor& editor, float value, Widget&& widget, Apply&& apply) {
    float v = value;
    const bool changed = widget(&v);
    if (ImGui::IsItemActivated()) editor.begin_pose_edit();
    if (changed) {
        apply(v);
        editor.pose_changed();
    }
    if (ImGui::IsItemDeactivated()) editor.end_pose_edit();
}

void draw_vector(Editor& editor, const char* name, bool translate, float speed, const char* format) {
    static const char* axes[] = {" X", " Y", " Z"};
    const Rig& rig = *editor.rig;
    const ControlChannels& active = editor.pose.channels[editor.selected_control];
    for (int k = 0; k < 3; ++k) {
        const std::string label = std::string(name) + axes[k];
        pose_field(
            editor, translate ? active.translate[k] : active.rotate[k],
            [&](float* x) { return ImGui::DragFloat(label.c_str(), x, speed, 0.0f, 0.0f, format); },
            [&](float x) {
                for (int c : editor.control_selection) {
                    const RigControl& ctrl = rig.controls[c];
                    if (translate && ctrl.translate) editor.pose.channels[c].translate[k] = x;
                    if (!translate && ctrl.rotate) editor.pose.channels[c].rotate[k] = x;
                }
            });
        test_hook_item("field:" + label);
    }
}

// The attribute of that name on every selected control, set within each one's range.
RigPose with_attribute(const Editor& editor, const std::string& name, float value) {
    RigPose next = editor.pose;
    for (int c : editor.control_selection) {
        const int a = editor.rig->find_attribute(c, name);
        if (a >= 0) next.attributes[a] = std::clamp(value, editor.rig->attributes[a].min, editor.rig->attributes[a].max);
    }
    return next;
}

void draw_attribute(Editor& editor, int a) {
    const RigAttribute& at = editor.rig->attributes[a];
    const float v = editor.pose.attributes[a];
    if (at.unit == AttributeUnit::Choice) {
        int choice = int(v);
        std::string items;
        for (const std::string& name : at.choices) items += name + '\0';
        if (ImGui::Combo(at.name.c_str(), &choice, items.c_str()))
            editor.set_pose(with_attribute(editor, at.name, float(choice)), at.name + " = " + at.choices[choice]);
    } else if (at.unit == AttributeUnit::Toggle) {
        bool on = v > 0.5f;
        if (ImGui::Checkbox(at.name.c_str(), &on)) editor.set_pose(with_attribute(editor, at.name, on ? 1.0f : 0.0f), at.name + (on ? " on" : " off"));
    } else {
        const char* format = at.unit == AttributeUnit::Percent ? "%.1f %%" : at.unit == AttributeUnit::Degrees ? "%.1f deg" : "%.3f";
        pose_field(
            editor, v, [&](float* x) { return ImGui::SliderFloat(at.name.c_str(), x, at.min, at.max, format); },
            [&](float x) { editor.pose = with_attribute(editor, at.name, x); });  // typed values stay within the range
    }
    test_hook_item("field:" + at.name);
}

void draw_ikfk(Editor& editor) {
    const RigModule* limb = editor.active_limb();
    if (!limb || limb->limb.ikfk < 0) return;
    const bool ik = editor.pose.attributes[limb->limb.ikfk] > 50.0f;
    ImGui::Text("%s is in %s", limb->name.c_str(), ik ? "IK" : "FK");
    ImGui::SameLine();
    if (ImGui::Button(ik ? "Switch to FK (K)" : "Switch to IK (K)")) editor.switch_ikfk();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Matches the other mode's controls to the pose first: nothing moves.");
}

void draw_channel_box(Editor& editor) {
    ImGui::TextDisabled("CHANNEL BOX");
    if (editor.selected_control < 0) {
        ImGui::TextWrapped("Click a control in the viewport or the picker. Arrows walk, W/E move/rotate.");
        return;
    }
    const Rig& rig = *editor.rig;
    const RigControl& c = rig.controls[editor.selected_control];
    ImGui::Text("%s", c.name.c_str());
    ImGui::TextDisabled("%s, module %s%s", c.kind.c_str(), c.module.c_str(),
                        editor.control_selection.size() > 1 ? (" (+" + std::to_string(editor.control_selection.size() - 1) + " more)").c_str() : "");
    ImGui::PushItemWidth(150.0f);
    if (c.translate) draw_vector(editor, "Translate", true, rig.height * 0.002f, "%.4f");
    if (c.rotate) draw_vector(editor, "Rotate", false, 0.5f, "%.2f");
    for (int a : c.attributes) draw_attribute(editor, a);
    ImGui::PopItemWidth();
    draw_ikfk(editor);
    if (ImGui::Button("Reset selected (R)")) editor.reset_selected_controls();
    ImGui::SameLine();
    if (ImGui::Button("Reset all (Shift+R)")) editor.reset_all_controls();
}

void draw_library_entry(Editor& editor, int i, float blend, bool selected_only, ThumbnailTextures& thumbnails) {
    const LibraryPose& p = editor.scene.project.library[i];
    ImGui::PushID(i);
    if (const GLuint tex = thumbnails.texture(p.thumbnail_png)) {
        ImGui::Image(ImTextureID(intptr_t(tex)), ImVec2(64, 64));
    } else {
        ImGui::Dummy(ImVec2(64, 64));
    }
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::Text("%s", p.name.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) editor.delete_library_pose(i);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Delete this pose");
    if (ImGui::SmallButton("Apply")) editor.apply_library_pose(i, false, 1.0f, selected_only);
    test_hook_item("pose:" + p.name);
    ImGui::SameLine();
    if (ImGui::SmallButton("Mirrored")) editor.apply_library_pose(i, true, 1.0f, selected_only);
    ImGui::SameLine();
    if (ImGui::SmallButton("Blend")) editor.apply_library_pose(i, false, blend / 100.0f, selected_only);
    ImGui::EndGroup();
    ImGui::PopID();
}

void draw_pose_library(Editor& editor, ViewportState& state, ThumbnailTextures& thumbnails) {
    ImGui::TextDisabled("POSES");
    static char name[64] = "pose";
    ImGui::SetNextItemWidth(150.0f);
    ImGui::InputText("##posename", name, sizeof name);
    ImGui::SameLine();
    if (ImGui::Button("Save pose")) state.request_save_pose = name;
    test_hook_item("button:SavePose");
    if (ImGui::Button("Mirror pose (M)")) editor.mirror_current_pose();
    ImGui::SameLine();
    if (ImGui::Button("Import...")) state.request_import_pose = true;
    ImGui::SameLine();
    if (ImGui::Button("Export...")) state.request_export_pose = true;
    static float blend = 50.0f;
    ImGui::SetNextItemWidth(150.0f);
    ImGui::SliderFloat("blend", &blend, 0.0f, 100.0f, "%.0f %%");
    static bool selected_only = false;
    ImGui::Checkbox("Selected controls only", &selected_only);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Apply a pose to the selection only: a hand pose on one hand.");
    ImGui::BeginChild("library", ImVec2(0, 0), true);
    for (int i = 0; i < int(editor.scene.project.library.size()); ++i) draw_library_entry(editor, i, blend, selected_only, thumbnails);
    if (editor.scene.project.library.empty()) ImGui::TextDisabled("No saved poses yet.");
    ImGui::EndChild();
}

}  // namespace

void draw_outliner(Editor& editor, float height_fraction) {
    const Rig& rig = *editor.rig;
    ImGui::TextDisabled("OUTLINER");
    ImGui::BeginChild("outliner", ImVec2(0, height_fraction < 1.0f ? ImGui::GetContentRegionAvail().y * height_fraction : 0.0f), true);
    for (const RigModule& m : rig.modules) {
        if (!ImGui::TreeNodeEx(m.name.c_str(), m.type == "root" || m.type == "spine" ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
        for (int c : m.controls)
            if (ImGui::Selectable((rig.controls[c].name + "##c").c_str(), is_selected(editor, c))) editor.select_control(c, click_mode());
        for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
            if (rig.skeleton.joints[j].module == m.name &&
                ImGui::Selectable((rig.skeleton.joints[j].name + "  (weights)").c_str(), editor.heat_joint == int(j))) {
                editor.heat_joint = editor.heat_joint == int(j) ? -1 : int(j);  // click again: heat map off
                editor.heat_changed = true;
            }
        ImGui::TreePop();
    }
    ImGui::EndChild();
}

void draw_rig_side_panel(Editor& editor, ViewportState& state, ThumbnailTextures& thumbnails) {
    if (!editor.rig || !editor.rig_mode) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - kRigPanelWidth, vp->WorkPos.y));
    ImGui::SetNextWindowSize(ImVec2(kRigPanelWidth, vp->WorkSize.y - 26.0f));
    ImGui::Begin("Channels", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::BeginChild("channelbox", ImVec2(0, ImGui::GetContentRegionAvail().y * 0.55f));
    draw_channel_box(editor);
    ImGui::EndChild();
    ImGui::Separator();
    draw_pose_library(editor, state, thumbnails);
    ImGui::End();
}

}  // namespace rs
