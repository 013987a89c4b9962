#include "ui/picker_panel.h"

#include "core/document/ikfk_grab.h"
#include "render/rig_drawing.h"
#include "ui/picker_layout.h"
#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

ImU32 to_u32(const glm::vec4& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

// The button's shape echoes the control's: round for rotating controls, square for IK ends
// and the body, a diamond for poles.
void draw_button(ImDrawList* dl, ImVec2 c, float r, ControlShape shape, ImU32 fill, ImU32 outline) {
    if (shape == ControlShape::Circle) {
        dl->AddCircleFilled(c, r, fill, 16);
        dl->AddCircle(c, r, outline, 16);
    } else if (shape == ControlShape::Diamond) {
        dl->AddQuadFilled({c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}, fill);
        dl->AddQuad({c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}, outline);
    } else {
        const float s = r * 0.85f;
        dl->AddRectFilled({c.x - s, c.y - s}, {c.x + s, c.y + s}, fill, 2.0f);
        dl->AddRect({c.x - s, c.y - s}, {c.x + s, c.y + s}, outline, 2.0f);
    }
}

}  // namespace

void draw_picker(Document& doc, ViewState& view) {
    if (!doc.rig()) return;
    if (view.picker_rig != doc.revisions().rig) {
        view.picker_layout = make_picker_layout(*doc.rig());
        view.picker_rig = doc.revisions().rig;
    }
    const PickerLayout& layout = view.picker_layout;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float scale = std::max(0.2f, std::min(avail.x / layout.canvas.x, avail.y / layout.canvas.y));
    // Centred in the space it has.
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + std::max(0.0f, 0.5f * (avail.x - layout.canvas.x * scale)));
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##bodymap", ImVec2(layout.canvas.x * scale, layout.canvas.y * scale));
    const bool hovered = ImGui::IsItemHovered();
    auto to_screen = [&](glm::vec2 p) { return ImVec2(origin.x + p.x * scale, origin.y + p.y * scale); };
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const int under = hovered ? picker_hit(layout, {(mouse.x - origin.x) / scale, (mouse.y - origin.y) / scale}) : -1;
    if (ImGui::IsItemClicked(0)) {
        const ImGuiIO& io = ImGui::GetIO();
        const SelectMode mode = io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
        if (under >= 0 && mode != SelectMode::Toggle && view.switch_on_grab) doc.grab_control(under, mode);
        else if (under >= 0 || mode == SelectMode::Replace) doc.select_control(under, mode);
    }

    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const glm::vec4& r : layout.insets)
        dl->AddRect(to_screen({r.x, r.y}), to_screen({r.x + r.z, r.y + r.w}), IM_COL32(90, 90, 100, 255), 4.0f);
    const Rig& rig = *doc.rig();
    const std::vector<int>& sel = doc.control_selection();
    const std::vector<bool> inactive = inactive_controls(rig, doc.pose());  // dimmed here as in the viewport
    for (const PickerButton& b : layout.buttons) {
        const RigControl& c = rig.controls[b.control];
        const bool selected = std::find(sel.begin(), sel.end(), b.control) != sel.end();
        const glm::vec4 color = control_color(c, false);
        const ImU32 fill = to_u32(selected ? control_colors::selected : inactive[b.control] ? dimmed(color) : color);
        const ImU32 outline = b.control == under || b.control == doc.active_control() ? IM_COL32(255, 255, 255, 255) : IM_COL32(20, 20, 20, 255);
        const ImVec2 p = to_screen(b.center);
        draw_button(dl, p, b.radius * scale, c.shape, fill, outline);
        if (test_hooks_enabled()) {
            char at[48];
            std::snprintf(at, sizeof at, "%.1f %.1f", p.x, p.y);
            test_hook("picker:" + c.name, at);
        }
    }
    if (under >= 0)
        ImGui::SetTooltip("%s%s", rig.controls[under].name.c_str(),
                          inactive[under] && view.switch_on_grab ? "\n(inactive: a click switches its limb, matched)" : "");
}

}  // namespace rs
