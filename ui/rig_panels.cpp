#include "ui/rig_panels.h"

#include "ui/channel_field.h"
#include "ui/timeline_panel.h"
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

bool is_selected(const Document& doc, int control) {
    const std::vector<int>& sel = doc.control_selection();
    return std::find(sel.begin(), sel.end(), control) != sel.end();
}


// One channel-box number (ui/channel_field.h). The widget edits a copy, so the undo step
// begins before the value changes; a drag or a typed value is one step, and so is each wheel
// notch. `apply` sets the value on every selected control that has the channel, as Maya's
// channel box does.
template <class Apply>
void pose_field(Document& doc, const std::string& label, float value, float min, float max, float speed, float wheel_step,
                const char* format, Apply&& apply) {
    float v = value;
    const FieldEdit edit = channel_field(label.c_str(), &v, min, max, speed, wheel_step, format);
    if (edit.wheel) {
        char text[64];
        std::snprintf(text, sizeof text, format, v);
        doc.set_pose(apply(v), label + " = " + text);
        return;
    }
    if (ImGui::IsItemActivated()) doc.begin_pose_edit();
    if (edit.changed) doc.edit_pose(apply(v));
    if (ImGui::IsItemDeactivated()) doc.end_pose_edit();
}

void draw_vector(Document& doc, const char* name, bool translate, float speed, float wheel_step, const char* format) {
    static const char* axes[] = {" X", " Y", " Z"};
    const Rig& rig = *doc.rig();
    const ControlChannels& active = doc.pose().channels[doc.active_control()];
    for (int k = 0; k < 3; ++k) {
        const std::string label = std::string(name) + axes[k];
        pose_field(
            doc, label, translate ? active.translate[k] : active.rotate[k], 0.0f, 0.0f, speed, wheel_step, format,
            [&](float x) {
                RigPose next = doc.pose();
                for (int c : doc.control_selection()) {
                    const RigControl& ctrl = rig.controls[c];
                    if (translate && ctrl.translate) next.channels[c].translate[k] = x;
                    if (!translate && ctrl.rotate) next.channels[c].rotate[k] = x;
                }
                return next;
            });
        channel_key_menu(doc, (translate ? 0 : 3) + k);  // right click: key it (ui/timeline_panel.h)
        test_hook_item("field:" + label);
    }
}

// The attribute of that name on every selected control, set within each one's range.
RigPose with_attribute(const Document& doc, const std::string& name, float value) {
    RigPose next = doc.pose();
    const Rig& rig = *doc.rig();
    for (int c : doc.control_selection()) {
        const int a = rig.find_attribute(c, name);
        if (a >= 0) next.attributes[a] = std::clamp(value, rig.attributes[a].min, rig.attributes[a].max);
    }
    return next;
}

void draw_attribute(Document& doc, int a) {
    const RigAttribute& at = doc.rig()->attributes[a];
    const float v = doc.pose().attributes[a];
    if (at.unit == AttributeUnit::Choice) {
        int choice = int(v);
        std::string items;
        for (const std::string& name : at.choices) items += name + '\0';
        if (ImGui::Combo(at.name.c_str(), &choice, items.c_str()))
            doc.set_pose(with_attribute(doc, at.name, float(choice)), at.name + " = " + at.choices[choice]);
    } else if (at.unit == AttributeUnit::Toggle) {
        bool on = v > 0.5f;
        if (ImGui::Checkbox(at.name.c_str(), &on)) doc.set_pose(with_attribute(doc, at.name, on ? 1.0f : 0.0f), at.name + (on ? " on" : " off"));
    } else {
        const char* format = at.unit == AttributeUnit::Percent ? "%.1f %%" : at.unit == AttributeUnit::Degrees ? "%.1f deg" : "%.3f";
        // A drag over the field's width covers a quarter of the range; a wheel notch 1/72 of it
        // (5 degrees of a -180..180 angle).
        pose_field(doc, at.name, v, at.min, at.max, range_drag_speed(at.min, at.max, ImGui::CalcItemWidth()),
                   (at.max - at.min) / 72.0f, format,
                   [&](float x) { return with_attribute(doc, at.name, x); });  // typed values stay within the range
    }
    attribute_key_menu(doc, a);
    test_hook_item("field:" + at.name);
}

void draw_ikfk(Document& doc) {
    const RigModule* limb = doc.active_limb();
    if (!limb || limb->limb.ikfk < 0) return;
    const bool ik = doc.pose().attributes[limb->limb.ikfk] > 50.0f;
    ImGui::Text("%s is in %s", limb->name.c_str(), ik ? "IK" : "FK");
    ImGui::SameLine();
    if (ImGui::Button(ik ? "Switch to FK (K)" : "Switch to IK (K)")) doc.switch_ikfk();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Matches the other mode's controls to the pose first: nothing moves.");
    if (ImGui::Button("Switch + key")) doc.switch_ikfk_keyed();
    test_hook_item("button:SwitchKey");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Switches matched and keys it on this frame (the switch stepped), with the pose before on the frame before: no pop. K does this with auto-key on.");
}

void draw_channel_box(Document& doc) {
    ImGui::TextDisabled("CHANNEL BOX");
    if (doc.active_control() < 0) {
        ImGui::TextWrapped("Click a control in the viewport or the picker. Arrows walk, W/E move/rotate.");
        return;
    }
    const Rig& rig = *doc.rig();
    const RigControl& c = rig.controls[doc.active_control()];
    ImGui::Text("%s", c.name.c_str());
    ImGui::TextDisabled("%s, module %s%s", c.kind.c_str(), c.module.c_str(),
                        doc.control_selection().size() > 1 ? (" (+" + std::to_string(doc.control_selection().size() - 1) + " more)").c_str() : "");
    ImGui::PushItemWidth(150.0f);
    if (c.translate) draw_vector(doc, "Translate", true, rig.height * 0.002f, rig.height * 0.01f, "%.4f");
    if (c.rotate) draw_vector(doc, "Rotate", false, 0.5f, 5.0f, "%.2f");
    for (int a : c.attributes) draw_attribute(doc, a);
    ImGui::PopItemWidth();
    draw_ikfk(doc);
    if (ImGui::Button("Reset selected (R)")) doc.reset_selected_controls();
    ImGui::SameLine();
    if (ImGui::Button("Reset all (Shift+R)")) doc.reset_all_controls();
}

void draw_library_entry(Document& doc, int i, float blend, bool selected_only, ThumbnailTextures& thumbnails) {
    const LibraryPose& p = doc.scene().project.library[i];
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
    if (ImGui::SmallButton("x")) doc.delete_library_pose(i);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Delete this pose");
    if (ImGui::SmallButton("Apply")) doc.apply_library_pose(i, false, 1.0f, selected_only);
    test_hook_item("pose:" + p.name);
    ImGui::SameLine();
    if (ImGui::SmallButton("Mirrored")) doc.apply_library_pose(i, true, 1.0f, selected_only);
    ImGui::SameLine();
    if (ImGui::SmallButton("Blend")) doc.apply_library_pose(i, false, blend / 100.0f, selected_only);
    // Applied and keyed at the current frame (with auto-key on, Apply and Mirrored key too).
    if (ImGui::SmallButton("As key")) doc.apply_library_pose_as_key(i, false, 1.0f, selected_only);
    test_hook_item("pose-key:" + p.name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Applies the pose and keys its controls at the current frame");
    ImGui::SameLine();
    if (ImGui::SmallButton("Mirrored as key")) doc.apply_library_pose_as_key(i, true, 1.0f, selected_only);
    ImGui::EndGroup();
    ImGui::PopID();
}

void draw_pose_library(Document& doc, ViewState& view, ThumbnailTextures& thumbnails) {
    ImGui::TextDisabled("POSES");
    ImGui::SetNextItemWidth(150.0f);
    ImGui::InputText("##posename", view.pose_name, sizeof view.pose_name, ImGuiInputTextFlags_AutoSelectAll);  // typing replaces
    test_hook_item("field:PoseName");
    ImGui::SameLine();
    if (ImGui::Button("Save pose")) view.request_save_pose = view.pose_name;
    test_hook_item("button:SavePose");
    if (ImGui::Button("Mirror pose (M)")) doc.mirror_current_pose();
    ImGui::SameLine();
    if (ImGui::Button("Import...")) view.request_import_pose = true;
    ImGui::SameLine();
    if (ImGui::Button("Export...")) view.request_export_pose = true;
    ImGui::SetNextItemWidth(150.0f);
    channel_field("blend", &view.pose_blend, 0.0f, 100.0f, range_drag_speed(0.0f, 100.0f, 150.0f), 5.0f, "%.0f %%");
    ImGui::Checkbox("Selected controls only", &view.pose_selected_only);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Apply a pose to the selection only: a hand pose on one hand.");
    ImGui::BeginChild("library", ImVec2(0, 0), true);
    for (int i = 0; i < int(doc.scene().project.library.size()); ++i)
        draw_library_entry(doc, i, view.pose_blend, view.pose_selected_only, thumbnails);
    if (doc.scene().project.library.empty()) ImGui::TextDisabled("No saved poses yet.");
    ImGui::EndChild();
}

}  // namespace

void draw_outliner(Document& doc, float height_fraction) {
    const Rig& rig = *doc.rig();
    ImGui::TextDisabled("OUTLINER");
    ImGui::BeginChild("outliner", ImVec2(0, height_fraction < 1.0f ? ImGui::GetContentRegionAvail().y * height_fraction : 0.0f), true);
    for (const RigModule& m : rig.modules) {
        if (!ImGui::TreeNodeEx(m.name.c_str(), m.type == "root" || m.type == "spine" ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
        for (int c : m.controls)
            if (ImGui::Selectable((rig.controls[c].name + "##c").c_str(), is_selected(doc, c))) doc.select_control(c, click_mode());
        for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
            if (rig.skeleton.joints[j].module == m.name &&
                ImGui::Selectable((rig.skeleton.joints[j].name + "  (weights)").c_str(), doc.heat_joint() == int(j)))
                doc.show_heat(doc.heat_joint() == int(j) ? -1 : int(j));  // click again: heat map off
        ImGui::TreePop();
    }
    ImGui::EndChild();
}

void draw_rig_side_panel(Document& doc, ViewState& view, ThumbnailTextures& thumbnails) {
    if (!doc.rig_mode()) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - kRigPanelWidth, vp->WorkPos.y));
    ImGui::SetNextWindowSize(ImVec2(kRigPanelWidth, vp->WorkSize.y - 26.0f));
    ImGui::Begin("Channels", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    bool painting = doc.paint_mode();
    ImGui::BeginChild("channelbox", ImVec2(0, ImGui::GetContentRegionAvail().y * (doc.paint_mode() ? 0.35f : 0.55f)));
    draw_channel_box(doc);
    ImGui::EndChild();
    ImGui::Separator();
    // Paint Weights takes the pose library's place; the channel box stays, so the pose stays live.
    if (ImGui::Checkbox("Paint Weights (P)", &painting)) doc.set_paint_mode(painting);
    test_hook_item("button:PaintWeights");
    if (doc.paint_mode()) view.paint.draw_panel(doc);
    else draw_pose_library(doc, view, thumbnails);
    ImGui::End();
}

}  // namespace rs
