#include "ui/channel_field.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>

namespace rs {

float range_drag_speed(float min, float max, float width) {
    return std::max(max - min, 0.0f) * kRangePerFieldWidth / std::max(width, 1.0f);
}

float modified_step(float base, bool shift, bool ctrl) { return base * (shift ? 0.1f : 1.0f) * (ctrl ? 10.0f : 1.0f); }

float wheel_nudged(float value, float notches, float step, float min, float max) {
    const float v = value + notches * step;
    return min < max ? std::clamp(v, min, max) : v;
}

FieldEdit channel_field(const char* label, float* value, float min, float max, float speed, float wheel_step,
                        const char* format) {
    const ImGuiIO& io = ImGui::GetIO();
    // ImGui itself drags ten times faster with Shift and a hundred times slower with Alt: undo
    // its Shift so ours (finer) holds.
    const float imgui_shift = io.KeyShift ? 10.0f : 1.0f;
    const float per_pixel = modified_step(speed, io.KeyShift, io.KeyCtrl) / imgui_shift;
    FieldEdit edit;
    const bool bounded = min < max;
    edit.changed = ImGui::DragFloat(label, value, per_pixel, bounded ? min : 0.0f, bounded ? max : 0.0f, format,
                                    bounded ? ImGuiSliderFlags_AlwaysClamp : ImGuiSliderFlags_None);
    if (bounded) {  // where the value sits in its range, drawn over the frame
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        const float w = ImGui::CalcItemWidth(), t = std::clamp((*value - min) / (max - min), 0.0f, 1.0f);
        ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(a.x, b.y - 3.0f), ImVec2(a.x + w * t, b.y), IM_COL32(90, 150, 250, 200));
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetItemUsingMouseWheel();  // the wheel nudges, not scrolls the panel
        if (io.MouseWheel != 0.0f && !ImGui::IsItemActive()) {
            *value = wheel_nudged(*value, io.MouseWheel, modified_step(wheel_step, io.KeyShift, io.KeyCtrl), min, max);
            edit.changed = edit.wheel = true;
        }
    }
    return edit;
}

}  // namespace rs
