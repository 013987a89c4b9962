// The timeline panel (see timeline_panel.h).
#include "ui/timeline_panel.h"

#include "ui/clip_panel.h"
#include "ui/panels.h"
#include "ui/rig_panels.h"
#include "ui/test_hooks.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rs {
namespace {

void hook_frame(const Document& doc) {
    if (!test_hooks_enabled()) return;
    // The frame and the active control's translation: GUI tests follow playback by these.
    char text[128];
    glm::vec3 t(0.0f);
    if (doc.rig() && doc.active_control() >= 0) t = doc.pose().channels[doc.active_control()].translate;
    std::snprintf(text, sizeof text, "%.3f %.5f %.5f %.5f", doc.current_frame(), t.x, t.y, t.z);
    test_hook("anim", text);
    std::string keys;
    for (float f : doc.selected_keyed_frames()) keys += (keys.empty() ? "" : " ") + std::to_string(int(std::lround(f)));
    test_hook("keys", keys.empty() ? "none" : keys);
}

void draw_clip_row(Document& doc, TimelineView& view) {
    const Clip* clip = doc.clip();
    // Widths chosen so the row, with the onion skin's fields, fits a 1280-pixel window.
    ImGui::SetNextItemWidth(92.0f);
    if (ImGui::BeginCombo("##clip", clip ? clip->name.c_str() : "(no clip)")) {
        for (int i = 0; i < int(doc.clips().size()); ++i)
            if (ImGui::Selectable(doc.clips()[i].name.c_str(), i == doc.current_clip())) doc.set_current_clip(i);
        draw_clip_menu(doc, view.new_clip, sizeof view.new_clip);  // new, rename, duplicate, delete (ui/clip_panel.h)
        ImGui::EndCombo();
    }
    test_hook_item("combo:Clip");  // while closed: the combo itself
    ImGui::SameLine();
    int fps = clip ? clip->fps : 24;
    const int fps_choices[3] = {24, 30, 60};
    ImGui::SetNextItemWidth(70.0f);
    if (ImGui::BeginCombo("##fps", (std::to_string(fps) + " fps").c_str())) {
        for (int f : fps_choices)
            if (ImGui::Selectable((std::to_string(f) + " fps").c_str(), f == fps)) doc.set_clip_fps(f);
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    int range[2] = {clip ? clip->start : 1, clip ? clip->end : 24};
    ImGui::SetNextItemWidth(80.0f);
    if (ImGui::InputInt2("##range", range, ImGuiInputTextFlags_EnterReturnsTrue) && clip) doc.set_clip_range(range[0], range[1]);
    ImGui::SameLine();
    const char* interps[3] = {"stepped", "linear", "smooth"};
    int interp = int(doc.key_interpolation());
    ImGui::SetNextItemWidth(72.0f);
    if (ImGui::Combo("##interp", &interp, interps, 3)) doc.set_key_interpolation(Interpolation(interp));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The interpolation of new keys (toggles and choices are always stepped)");
    ImGui::SameLine();
    bool loop = doc.loop();
    if (ImGui::Checkbox("Loop", &loop)) doc.set_loop(loop);
    ImGui::SameLine();
    bool auto_key = doc.auto_key();
    if (auto_key) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.6f, 0.15f, 0.15f, 1.0f));
    if (ImGui::Checkbox("Auto-key", &auto_key)) doc.set_auto_key(auto_key);
    if (auto_key) ImGui::PopStyleColor();
}

// Onion skin (O): on/off, ghosts before and after (0..5 each) and the frames between them.
void draw_onion_row(Document& doc, OnionSettings& onion) {
    ImGui::SameLine();
    bool on = onion.on;
    if (ImGui::Checkbox("Onion", &on)) toggle_onion(doc, onion);
    test_hook_item("checkbox:Onion");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Onion skin (O): ghosts of the mesh, before the frame red, after it green");
    if (!onion.on) return;
    const auto field = [](const char* id, const char* tip, int& value, int lo, int hi) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(22.0f);  // one digit: the row fits a 1280-pixel window
        ImGui::DragInt(id, &value, 0.1f, lo, hi, "%d", ImGuiSliderFlags_AlwaysClamp);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    };
    field("##onion_before", "Ghosts before the current frame", onion.before, 0, 5);
    field("##onion_after", "Ghosts after the current frame", onion.after, 0, 5);
    field("##onion_step", "Frames between ghosts", onion.step, 1, 12);
    test_hook_item("field:OnionStep");
}

void draw_transport_row(Document& doc, TimelineView& view) {
    const Clip* clip = doc.clip();
    // Transport: start, key back, frame back, play/pause, frame on, key on, end.
    if (ImGui::Button("|<") && clip) doc.set_frame(float(clip->start));
    ImGui::SameLine();
    if (ImGui::Button("<K")) doc.step_key(-1);
    ImGui::SameLine();
    if (ImGui::Button("<")) doc.step_frame(-1);
    ImGui::SameLine();
    if (ImGui::Button(doc.playing() ? "Pause" : "Play", ImVec2(50.0f, 0.0f))) {
        doc.set_playing(!doc.playing());
        view.last_time = -1.0;
    }
    test_hook_item("button:Play");
    ImGui::SameLine();
    if (ImGui::Button(">")) doc.step_frame(+1);
    ImGui::SameLine();
    if (ImGui::Button("K>")) doc.step_key(+1);
    ImGui::SameLine();
    if (ImGui::Button(">|") && clip) doc.set_frame(float(clip->end));
    ImGui::SameLine();
    if (ImGui::Button("Key (S)")) doc.key_selected();
    test_hook_item("button:SetKey");
    if (ImGui::BeginPopupContextItem()) {  // right click: the whole rig at once (Maya's "Key all")
        if (ImGui::MenuItem("Key every control")) doc.key_all();
        test_hook_item("menu:KeyAll");
        ImGui::EndPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Delete key")) doc.delete_keys_here();
    ImGui::SameLine();
    // The selected controls' keys on this frame, pasted on another frame (mirrored: onto the
    // other side's controls).
    if (ImGui::Button("Copy")) doc.copy_keys();
    ImGui::SameLine();
    if (ImGui::Button("Paste")) doc.paste_keys(false);
    ImGui::SameLine();
    if (ImGui::Button("Paste mirrored")) doc.paste_keys(true);
    ImGui::SameLine();
    ImGui::Text("frame %g", std::round(doc.current_frame() * 10.0f) / 10.0f);
}

constexpr float kLeftColumn = 96.0f;  // the Rows and Curves buttons, the dope sheet's control names

// The frame axis the ruler and the dope sheet's rows share.
struct FrameAxis {
    float x0 = 0.0f, per_frame = 1.0f;
    int start = 1, end = 24;
    float x_of(float f) const { return x0 + (f - float(start)) * per_frame; }
    float frame_at(float x) const {
        return std::clamp(std::round((x - x0) / per_frame) + float(start), float(start), float(end));
    }
};

// The dope sheet's rows: the selected controls in the rig's order, or every keyed control.
std::vector<std::string> dope_rows(const Document& doc) {
    std::vector<std::string> out;
    if (!doc.rig()) return out;
    const std::vector<RigControl>& controls = doc.rig()->controls;
    std::vector<int> selected = doc.control_selection();
    std::sort(selected.begin(), selected.end());
    for (int c : selected) out.push_back(controls[c].name);
    if (selected.empty() && doc.clip())
        for (const RigControl& c : controls) {
            const auto it = doc.clip()->controls.find(c.name);
            if (it != doc.clip()->controls.end() && !it->second.empty()) out.push_back(c.name);
        }
    return out;
}

int rows_shown(const Document& doc) { return std::clamp(int(dope_rows(doc).size()), 1, kDopeRowsShown); }

// The left column: Rows (the dope sheet) and Curves (the curve view), stacked small buttons.
void draw_left_buttons(TimelineView& view) {
    ImGui::BeginGroup();
    if (ImGui::SmallButton(view.rows ? "- Rows" : "+ Rows")) view.rows = !view.rows, view.row_scroll = 0;
    test_hook_item("button:Rows");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The dope sheet: a row of keys per selected control (every keyed control with none selected)");
    if (ImGui::SmallButton("Curves")) view.curve.open = !view.curve.open;
    test_hook_item("button:Curves");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The curve view of the active control's channels");
    ImGui::EndGroup();
    ImGui::SameLine(kLeftColumn + ImGui::GetStyle().WindowPadding.x);
}

// The ruler: one tick per frame (labels where they fit), the keys of the selected controls as
// yellow ticks, the current frame as a red line. Click or drag scrubs; a drag that starts on a
// key tick moves those keys when released.
FrameAxis draw_ruler(Document& doc, TimelineView& view) {
    const Clip* clip = doc.clip();
    const int start = clip ? clip->start : 1, end = clip ? clip->end : 24;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x), height = 34.0f;
    ImGui::InvisibleButton("##ruler", ImVec2(width, height));
    const float margin = 10.0f;
    const FrameAxis axis{p0.x + margin, (width - 2.0f * margin) / float(std::max(1, end - start)), start, end};
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(38, 40, 44, 255));
    const float per_frame = axis.per_frame;
    const int label_every = per_frame >= 18.0f ? 1 : per_frame >= 7.0f ? 5 : per_frame >= 3.0f ? 10 : 50;
    for (int f = start; f <= end; ++f) {
        const bool labelled = (f - start) % label_every == 0 || f == end;
        const float x = axis.x_of(float(f));
        draw->AddLine(ImVec2(x, p0.y + height - (labelled ? 12.0f : 6.0f)), ImVec2(x, p0.y + height), IM_COL32(150, 150, 150, 255));
        if (labelled) draw->AddText(ImVec2(x + 2.0f, p0.y + 2.0f), IM_COL32(180, 180, 180, 255), std::to_string(f).c_str());
    }
    const std::vector<float> keys = doc.selected_keyed_frames();
    for (float k : keys) {
        const float x = axis.x_of(k);
        const bool dragged = view.dragged_key >= 0.0f && std::abs(k - view.dragged_key) < 1e-3f;
        draw->AddRectFilled(ImVec2(x - 2.5f, p0.y + 14.0f), ImVec2(x + 2.5f, p0.y + height - 2.0f),
                            dragged ? IM_COL32(255, 240, 150, 120) : IM_COL32(240, 200, 40, 255));
    }
    if (view.dragged_key >= 0.0f && view.drag_to >= 0.0f) {
        const float x = axis.x_of(view.drag_to);
        draw->AddRectFilled(ImVec2(x - 2.5f, p0.y + 14.0f), ImVec2(x + 2.5f, p0.y + height - 2.0f), IM_COL32(255, 240, 150, 255));
    }
    const float now = std::clamp(doc.current_frame(), float(start), float(end));
    draw->AddLine(ImVec2(axis.x_of(now), p0.y), ImVec2(axis.x_of(now), p0.y + height), IM_COL32(230, 60, 50, 255), 2.0f);

    const float mx = ImGui::GetIO().MousePos.x;
    if (ImGui::IsItemActivated()) {  // the press: on a key tick it grabs the keys, else it scrubs
        view.dragged_key = -1.0f;
        for (float k : keys)
            if (std::abs(axis.x_of(k) - mx) <= 4.0f) view.dragged_key = k;
        view.scrubbing = view.dragged_key < 0.0f;
        if (doc.playing()) doc.set_playing(false);
    }
    if (ImGui::IsItemActive()) {
        if (view.scrubbing && axis.frame_at(mx) != doc.current_frame()) doc.set_frame(axis.frame_at(mx));
        if (view.dragged_key >= 0.0f) view.drag_to = axis.frame_at(mx);
    }
    if (ImGui::IsItemDeactivated()) {
        if (view.dragged_key >= 0.0f && view.drag_to >= 0.0f && view.drag_to != view.dragged_key) {
            doc.move_keys(view.dragged_key, view.drag_to);
            doc.set_frame(view.drag_to);
        } else if (view.dragged_key >= 0.0f) {
            doc.set_frame(view.dragged_key);  // a click on a key tick goes to its frame
        }
        view.scrubbing = false;
        view.dragged_key = view.drag_to = -1.0f;
    }
    if (test_hooks_enabled()) {  // where the first and last frames are: "x_start y x_end"
        char text[96];
        std::snprintf(text, sizeof text, "%.1f %.1f %.1f", axis.x_of(float(start)), p0.y + height * 0.5f, axis.x_of(float(end)));
        test_hook("timeline", text);
    }
    return axis;
}

// A press on a row's tick selects that key (control and frame); released where it was, it goes
// to the key's frame; dragged, it moves that control's keys on that frame (one undo step).
void drag_row_key(Document& doc, TimelineView& view, const FrameAxis& axis, const std::vector<std::string>& rows,
                  float top) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (ImGui::IsItemActivated()) {
        view.row_drag.clear();
        const int row = view.row_scroll + int((mouse.y - top) / kDopeRowHeight);
        if (row >= 0 && row < int(rows.size()) && doc.clip())
            for (float k : keyed_frames(*doc.clip(), {rows[row]}))
                if (std::abs(axis.x_of(k) - mouse.x) <= 4.0f) view.row_drag = rows[row], view.row_from = k;
        if (!view.row_drag.empty()) {
            view.key_control = view.row_drag, view.key_frame = view.row_from;
            if (doc.playing()) doc.set_playing(false);
        }
    }
    if (!view.row_drag.empty() && ImGui::IsItemActive()) view.row_to = axis.frame_at(mouse.x);
    if (!view.row_drag.empty() && ImGui::IsItemDeactivated()) {
        if (view.row_to >= 0.0f && view.row_to != view.row_from && doc.move_control_keys(view.row_drag, view.row_from, view.row_to))
            view.key_frame = view.row_to;
        doc.set_frame(view.key_frame);
        view.row_drag.clear();
        view.row_from = view.row_to = -1.0f;
    }
}

// The dope sheet: a row per control, its name on the left and its key ticks on the ruler's
// axis; the wheel scrolls when there are more rows than shown.
void draw_rows(Document& doc, TimelineView& view, const FrameAxis& axis, float right) {
    const std::vector<std::string> rows = dope_rows(doc);
    const int shown = rows_shown(doc);
    view.row_scroll = std::clamp(view.row_scroll, 0, std::max(0, int(rows.size()) - shown));
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##dope", ImVec2(std::max(50.0f, right - p0.x), float(shown) * kDopeRowHeight));
    if (ImGui::IsItemHovered() && ImGui::GetIO().MouseWheel != 0.0f)
        view.row_scroll = std::clamp(view.row_scroll - int(ImGui::GetIO().MouseWheel), 0, std::max(0, int(rows.size()) - shown));
    drag_row_key(doc, view, axis, rows, p0.y);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    if (rows.empty()) {
        draw->AddText(ImVec2(p0.x + 4.0f, p0.y + 2.0f), IM_COL32(150, 150, 150, 255), "No keyed controls");
        return;
    }
    for (int i = 0; i < shown && view.row_scroll + i < int(rows.size()); ++i) {
        const std::string& name = rows[view.row_scroll + i];
        const float y = p0.y + float(i) * kDopeRowHeight;
        draw->AddRectFilled(ImVec2(axis.x0 - 10.0f, y), ImVec2(right, y + kDopeRowHeight - 1.0f),
                            i % 2 ? IM_COL32(40, 42, 46, 255) : IM_COL32(46, 48, 53, 255));
        draw->PushClipRect(ImVec2(p0.x, y), ImVec2(p0.x + kLeftColumn - 4.0f, y + kDopeRowHeight), true);
        draw->AddText(ImVec2(p0.x + 2.0f, y + 2.0f), IM_COL32(200, 200, 200, 255), name.c_str());
        draw->PopClipRect();
        for (float k : doc.clip() ? keyed_frames(*doc.clip(), {name}) : std::vector<float>{}) {
            const bool picked = name == view.key_control && std::abs(k - view.key_frame) < 1e-3f;
            const bool moving = name == view.row_drag && std::abs(k - view.row_from) < 1e-3f;
            const float x = axis.x_of(k);
            draw->AddRectFilled(ImVec2(x - 2.5f, y + 3.0f), ImVec2(x + 2.5f, y + kDopeRowHeight - 4.0f),
                                moving ? IM_COL32(255, 240, 150, 120) : picked ? IM_COL32(255, 255, 255, 255) : IM_COL32(240, 200, 40, 255));
        }
        if (name == view.row_drag && view.row_to >= 0.0f) {
            const float x = axis.x_of(view.row_to);
            draw->AddRectFilled(ImVec2(x - 2.5f, y + 3.0f), ImVec2(x + 2.5f, y + kDopeRowHeight - 4.0f), IM_COL32(255, 240, 150, 255));
        }
        test_hook("dope-row:" + name, std::to_string(y + 0.5f * kDopeRowHeight));
    }
    const float now = axis.x_of(std::clamp(doc.current_frame(), float(axis.start), float(axis.end)));
    draw->AddLine(ImVec2(now, p0.y), ImVec2(now, p0.y + float(shown) * kDopeRowHeight), IM_COL32(230, 60, 50, 255), 2.0f);
    if (test_hooks_enabled())
        test_hook("dope-key", view.key_frame >= 0.0f ? view.key_control + " " + std::to_string(int(std::lround(view.key_frame))) : "none");
}

}  // namespace

void toggle_onion(Document& doc, OnionSettings& onion) {
    onion.on = !onion.on;
    doc.report(onion.on ? "Onion skin on: " + std::to_string(onion.before) + " ghost(s) before, " +
                                   std::to_string(onion.after) + " after, every " + std::to_string(onion.step) + " frame(s)"
                             : std::string("Onion skin off"));
}

float timeline_height(const Document& doc, const TimelineView& view) {
    if (!doc.rig_mode()) return 0.0f;
    return kTimelineHeight + (view.rows ? 4.0f + float(rows_shown(doc)) * kDopeRowHeight : 0.0f);
}

void draw_timeline(Document& doc, TimelineView& view, OnionSettings& onion) {
    draw_curve_view(doc, view.curve);
    if (!doc.rig_mode()) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float left = kPanelWidth, right = kRigPanelWidth, height = timeline_height(doc, view);
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + left, vp->WorkPos.y + vp->WorkSize.y - 26.0f - height));
    ImGui::SetNextWindowSize(ImVec2(std::max(200.0f, vp->WorkSize.x - left - right), height));
    ImGui::Begin("##timeline", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                            ImGuiWindowFlags_NoScrollWithMouse);
    draw_clip_row(doc, view);
    draw_onion_row(doc, onion);
    draw_transport_row(doc, view);
    draw_left_buttons(view);
    const FrameAxis axis = draw_ruler(doc, view);
    if (view.rows) draw_rows(doc, view, axis, ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x);
    ImGui::End();
    hook_frame(doc);
}

void advance_playback(Document& doc, TimelineView& view, double now) {
    if (!doc.playing()) {
        view.last_time = -1.0;
        return;
    }
    if (view.last_time >= 0.0) doc.advance(std::min(now - view.last_time, 0.25));  // a stall is not a jump
    view.last_time = now;
}

void channel_key_menu(Document& doc, int channel) {
    if (!ImGui::BeginPopupContextItem()) return;
    if (ImGui::MenuItem("Key this channel")) doc.key_channel(doc.active_control(), channel);
    if (ImGui::MenuItem("Key selected controls (S)")) doc.key_selected();
    if (ImGui::MenuItem("Show curve")) request_curve(channel);
    test_hook_item("menu:ShowCurve");
    ImGui::EndPopup();
}

void attribute_key_menu(Document& doc, int attribute) {
    if (!ImGui::BeginPopupContextItem()) return;
    if (ImGui::MenuItem("Key this attribute")) doc.key_attribute(attribute);
    if (ImGui::MenuItem("Key selected controls (S)")) doc.key_selected();
    ImGui::EndPopup();
}

}  // namespace rs
