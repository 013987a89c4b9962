// The curve view (see curve_view_panel.h).
#include "ui/curve_view_panel.h"

#include "core/anim/curve_edit.h"
#include "ui/test_hooks.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rs {
namespace {

int g_requested_channel = -1;  // request_curve's channel, taken by the next draw
bool g_hovered = false;        // the mouse was over the view at its last draw

const AnimCurve* shown_curve(const Document& doc, int control, int channel) {
    if (!doc.rig() || !doc.clip() || control < 0 || control >= int(doc.rig()->controls.size()) || channel < 0 ||
        channel >= kChannelCount)
        return nullptr;
    const auto it = doc.clip()->controls.find(doc.rig()->controls[control].name);
    if (it == doc.clip()->controls.end() || it->second.channels[channel].empty()) return nullptr;
    return &it->second.channels[channel];
}

std::vector<int> keyed_channels(const Document& doc, int control) {
    std::vector<int> out;
    for (int c = 0; c < kChannelCount; ++c)
        if (shown_curve(doc, control, c)) out.push_back(c);
    return out;
}

// The clip's range and every key in frames; the curve's values there with a tenth of margin
// (a flat curve gets a small fixed span: 0.05 m or 5 degrees either side).
void frame_all(const Document& doc, CurveView& view, const AnimCurve& curve) {
    float f0 = float(doc.clip()->start), f1 = float(doc.clip()->end);
    f0 = std::min(f0, curve.keys.front().frame), f1 = std::max(f1, curve.keys.back().frame);
    if (f1 - f0 < 1.0f) f1 = f0 + 1.0f;
    const float pad_f = 0.03f * (f1 - f0);
    view.f0 = f0 - pad_f, view.f1 = f1 + pad_f;
    const ValueRange r = curve_value_range(curve, f0, f1, 256);
    const float span = r.hi - r.lo;
    const float pad = span > 1e-6f ? 0.1f * span : std::max(0.1f * std::abs(r.lo), is_rotate_channel(view.channel) ? 5.0f : 0.05f);
    view.v0 = r.lo - pad, view.v1 = r.hi + pad;
    view.framed = true;
}

// A step of 1, 2 or 5 times a power of ten giving about `count` divisions of `range`.
float nice_step(float range, float count) {
    const float raw = std::max(range / count, 1e-9f);
    const float mag = std::pow(10.0f, std::floor(std::log10(raw)));
    const float n = raw / mag;
    return (n < 1.5f ? 1.0f : n < 3.0f ? 2.0f : n < 7.0f ? 5.0f : 10.0f) * mag;
}

// Where the plot is on screen and how frames and values map to it.
struct Plot {
    float x0, y0, x1, y1;  // the plot's rectangle (inside the axes' labels)
    float f0, f1, v0, v1;
    float x_of(float f) const { return x0 + (f - f0) / (f1 - f0) * (x1 - x0); }
    float y_of(float v) const { return y1 - (v - v0) / (v1 - v0) * (y1 - y0); }
    float frames_per_px() const { return (f1 - f0) / (x1 - x0); }
    float values_per_px() const { return (v1 - v0) / (y1 - y0); }
};

void draw_axes(ImDrawList* draw, const Plot& p) {
    const ImU32 grid = IM_COL32(62, 64, 70, 255), label = IM_COL32(170, 170, 170, 255);
    const float vs = nice_step(p.v1 - p.v0, 6.0f);
    char text[32];
    for (float v = std::ceil(p.v0 / vs) * vs; v <= p.v1; v += vs) {
        const float y = p.y_of(v);
        draw->AddLine(ImVec2(p.x0, y), ImVec2(p.x1, y), grid);
        std::snprintf(text, sizeof text, "%.4g", std::abs(v) < vs * 1e-3f ? 0.0f : v);
        draw->AddText(ImVec2(p.x0 - 6.0f - ImGui::CalcTextSize(text).x, y - 7.0f), label, text);
    }
    const float fs = std::max(1.0f, nice_step(p.f1 - p.f0, 10.0f));
    for (float f = std::ceil(p.f0 / fs) * fs; f <= p.f1; f += fs) {
        const float x = p.x_of(f);
        draw->AddLine(ImVec2(x, p.y0), ImVec2(x, p.y1), grid);
        std::snprintf(text, sizeof text, "%d", int(std::lround(f)));
        draw->AddText(ImVec2(x - 0.5f * ImGui::CalcTextSize(text).x, p.y1 + 2.0f), label, text);
    }
    draw->AddRect(ImVec2(p.x0, p.y0), ImVec2(p.x1, p.y1), IM_COL32(90, 92, 98, 255));
}

// The curve, one sample per pixel column, through the same sample_curve as playback.
void draw_curve(ImDrawList* draw, const Plot& p, const AnimCurve& curve) {
    const int n = std::max(2, int(p.x1 - p.x0) + 1);
    const std::vector<float> values = sample_curve_span(curve, p.f0, p.f1, n);
    std::vector<ImVec2> points(values.size());
    for (int i = 0; i < n; ++i) points[i] = ImVec2(p.x0 + (p.x1 - p.x0) * float(i) / float(n - 1), p.y_of(values[i]));
    draw->AddPolyline(points.data(), n, IM_COL32(90, 200, 110, 255), 0, 1.5f);
}

// Press on a dot: the drag starts (its frame limits are the neighbours' frames and the clip's
// range). Held: value and whole-frame time from the mouse's travel. Release: one undo step.
void drag_keys(Document& doc, CurveView& view, const Plot& p, const AnimCurve& curve) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (ImGui::IsItemActivated()) {
        view.selected_key = -1;
        float best = 7.0f;  // pixels
        for (size_t i = 0; i < curve.keys.size(); ++i) {
            const float d = std::hypot(p.x_of(curve.keys[i].frame) - mouse.x, p.y_of(curve.keys[i].value) - mouse.y);
            if (d <= best) best = d, view.selected_key = int(i);
        }
        if (view.selected_key >= 0) {
            const size_t k = size_t(view.selected_key);
            view.dragging = true;
            view.key_frame = view.grab_frame = curve.keys[k].frame;
            view.grab_value = curve.keys[k].value;
            view.grab_x = mouse.x, view.grab_y = mouse.y;
            view.min_frame = k > 0 ? curve.keys[k - 1].frame + 1.0f : float(doc.clip()->start);
            view.max_frame = k + 1 < curve.keys.size() ? curve.keys[k + 1].frame - 1.0f : float(doc.clip()->end);
            view.min_frame = std::max(view.min_frame, float(doc.clip()->start));
            view.max_frame = std::min(view.max_frame, float(doc.clip()->end));
            doc.begin_key_drag();
        }
    }
    if (view.dragging && ImGui::IsItemActive()) {
        float frame = view.grab_frame + (mouse.x - view.grab_x) * p.frames_per_px();
        frame = std::round(frame) == std::round(view.grab_frame) ? view.grab_frame : std::round(frame);  // a fractional key keeps its frame until it moves
        frame = view.min_frame <= view.max_frame ? std::clamp(frame, view.min_frame, view.max_frame) : view.grab_frame;
        const float value = view.grab_value - (mouse.y - view.grab_y) * p.values_per_px();
        const AnimKey* now = curve.key_at(view.key_frame);
        if (now && (frame != view.key_frame || value != now->value) &&
            doc.set_key(view.control, view.channel, view.key_frame, frame, value))
            view.key_frame = frame;
    }
    if (view.dragging && ImGui::IsItemDeactivated()) {
        doc.end_key_drag();
        view.dragging = false;
    }
}

void hook_plot(const Plot& p, const AnimCurve& curve) {
    if (!test_hooks_enabled()) return;
    char text[96];
    std::snprintf(text, sizeof text, "%.9g %.9g", p.values_per_px(), p.frames_per_px());
    test_hook("curve-scale", text);
    std::string dots;
    for (const AnimKey& k : curve.keys) {
        std::snprintf(text, sizeof text, "%s%.2f %.2f", dots.empty() ? "" : " ", p.x_of(k.frame), p.y_of(k.value));
        dots += text;
    }
    test_hook("curve-keys", dots);
}

void channel_combo(const Document& doc, CurveView& view) {
    const std::string& name = doc.rig()->controls[view.control].name;
    const std::string shown = view.channel >= 0 ? name + "." + channel_name(view.channel) : name + " (no keys)";
    ImGui::SetNextItemWidth(220.0f);
    if (ImGui::BeginCombo("##curve_channel", shown.c_str())) {
        for (int c : keyed_channels(doc, view.control))
            if (ImGui::Selectable(channel_name(c), c == view.channel)) view.channel = c, view.framed = false, view.selected_key = -1;
        ImGui::EndCombo();
    }
}

}  // namespace

void request_curve(int channel) { g_requested_channel = channel; }

bool curve_view_hovered() { return g_hovered; }

void draw_curve_view(Document& doc, CurveView& view) {
    g_hovered = false;
    if (g_requested_channel >= 0) {
        view.open = true, view.channel = g_requested_channel, view.control = doc.active_control();
        view.framed = false, view.selected_key = -1;
        g_requested_channel = -1;
    }
    if (!view.open || !doc.rig_mode()) return;
    if (view.control != doc.active_control() && !view.dragging) {  // follows the selection
        view.control = doc.active_control();
        view.framed = false, view.selected_key = -1;
    }
    if (!view.dragging && !shown_curve(doc, view.control, view.channel)) {
        const std::vector<int> keyed = keyed_channels(doc, view.control);
        view.channel = keyed.empty() ? -1 : keyed.front();
        view.framed = false;
    }
    // At first over the top of the 3D view, between the side panels: the feet stay in sight.
    ImGui::SetNextWindowSize(ImVec2(654.0f, 280.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImVec2(318.0f, 26.0f), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Curve view", &view.open)) {
        ImGui::End();
        return;
    }
    g_hovered = ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows);
    const AnimCurve* curve = shown_curve(doc, view.control, view.channel);
    if (view.control < 0) {
        ImGui::TextDisabled("Select a keyed control to see its curves.");
        ImGui::End();
        return;
    }
    channel_combo(doc, view);
    ImGui::SameLine();
    if (ImGui::Button("Frame all (F)") && curve) frame_all(doc, view, *curve);
    test_hook_item("button:FrameAll");
    if (curve && view.selected_key >= 0 && view.selected_key < int(curve->keys.size())) {
        const AnimKey& k = curve->keys[size_t(view.selected_key)];
        ImGui::SameLine();
        ImGui::Text("key: frame %g, value %.4f, %s", k.frame, k.value, interpolation_name(k.interp));
    }
    if (!curve) {
        ImGui::TextDisabled("%s has no keys.", doc.rig()->controls[view.control].name.c_str());
        ImGui::End();
        return;
    }
    if (!view.framed || (ImGui::IsWindowHovered() && ImGui::IsKeyPressed(GLFW_KEY_F, false) && !view.dragging))
        frame_all(doc, view, *curve);

    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 size(std::max(avail.x, 200.0f), std::max(avail.y, 120.0f));
    ImGui::InvisibleButton("##curve", size);
    const Plot plot{p0.x + 56.0f, p0.y + 8.0f, p0.x + size.x - 10.0f, p0.y + size.y - 18.0f, view.f0, view.f1, view.v0, view.v1};
    drag_keys(doc, view, plot, *curve);
    curve = shown_curve(doc, view.control, view.channel);  // the drag may have edited it
    if (!curve) {
        ImGui::End();
        return;
    }

    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(34, 36, 40, 255));
    draw_axes(draw, plot);
    draw->PushClipRect(ImVec2(plot.x0, plot.y0), ImVec2(plot.x1, plot.y1), true);
    const float now = plot.x_of(doc.current_frame());
    draw->AddLine(ImVec2(now, plot.y0), ImVec2(now, plot.y1), IM_COL32(230, 60, 50, 255), 2.0f);
    draw_curve(draw, plot, *curve);
    for (size_t i = 0; i < curve->keys.size(); ++i) {
        const ImVec2 at(plot.x_of(curve->keys[i].frame), plot.y_of(curve->keys[i].value));
        const bool selected = int(i) == view.selected_key;
        draw->AddCircleFilled(at, selected ? 5.0f : 4.0f, selected ? IM_COL32(255, 255, 255, 255) : IM_COL32(240, 200, 40, 255));
    }
    draw->PopClipRect();
    hook_plot(plot, *curve);
    ImGui::End();
}

}  // namespace rs
