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
    ImGui::SetNextItemWidth(110.0f);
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
    ImGui::SetNextItemWidth(90.0f);
    if (ImGui::InputInt2("##range", range, ImGuiInputTextFlags_EnterReturnsTrue) && clip) doc.set_clip_range(range[0], range[1]);
    ImGui::SameLine();
    const char* interps[3] = {"stepped", "linear", "smooth"};
    int interp = int(doc.key_interpolation());
    ImGui::SetNextItemWidth(80.0f);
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

// The ruler: one tick per frame (labels where they fit), the keys of the selected controls as
// yellow ticks, the current frame as a red line. Click or drag scrubs; a drag that starts on a
// key tick moves those keys when released.
void draw_ruler(Document& doc, TimelineView& view) {
    const Clip* clip = doc.clip();
    const int start = clip ? clip->start : 1, end = clip ? clip->end : 24;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x), height = 34.0f;
    ImGui::InvisibleButton("##ruler", ImVec2(width, height));
    const float margin = 10.0f;
    const float per_frame = (width - 2.0f * margin) / float(std::max(1, end - start));
    auto x_of = [&](float f) { return p0.x + margin + (f - float(start)) * per_frame; };
    auto frame_at = [&](float x) { return std::clamp(std::round((x - p0.x - margin) / per_frame) + float(start), float(start), float(end)); };
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(38, 40, 44, 255));
    const int label_every = per_frame >= 18.0f ? 1 : per_frame >= 7.0f ? 5 : per_frame >= 3.0f ? 10 : 50;
    for (int f = start; f <= end; ++f) {
        const bool labelled = (f - start) % label_every == 0 || f == end;
        const float x = x_of(float(f));
        draw->AddLine(ImVec2(x, p0.y + height - (labelled ? 12.0f : 6.0f)), ImVec2(x, p0.y + height), IM_COL32(150, 150, 150, 255));
        if (labelled) draw->AddText(ImVec2(x + 2.0f, p0.y + 2.0f), IM_COL32(180, 180, 180, 255), std::to_string(f).c_str());
    }
    const std::vector<float> keys = doc.selected_keyed_frames();
    for (float k : keys) {
        const float x = x_of(k);
        const bool dragged = view.dragged_key >= 0.0f && std::abs(k - view.dragged_key) < 1e-3f;
        draw->AddRectFilled(ImVec2(x - 2.5f, p0.y + 14.0f), ImVec2(x + 2.5f, p0.y + height - 2.0f),
                            dragged ? IM_COL32(255, 240, 150, 120) : IM_COL32(240, 200, 40, 255));
    }
    if (view.dragged_key >= 0.0f && view.drag_to >= 0.0f) {
        const float x = x_of(view.drag_to);
        draw->AddRectFilled(ImVec2(x - 2.5f, p0.y + 14.0f), ImVec2(x + 2.5f, p0.y + height - 2.0f), IM_COL32(255, 240, 150, 255));
    }
    const float now = std::clamp(doc.current_frame(), float(start), float(end));
    draw->AddLine(ImVec2(x_of(now), p0.y), ImVec2(x_of(now), p0.y + height), IM_COL32(230, 60, 50, 255), 2.0f);

    const float mx = ImGui::GetIO().MousePos.x;
    if (ImGui::IsItemActivated()) {  // the press: on a key tick it grabs the keys, else it scrubs
        view.dragged_key = -1.0f;
        for (float k : keys)
            if (std::abs(x_of(k) - mx) <= 4.0f) view.dragged_key = k;
        view.scrubbing = view.dragged_key < 0.0f;
        if (doc.playing()) doc.set_playing(false);
    }
    if (ImGui::IsItemActive()) {
        if (view.scrubbing && frame_at(mx) != doc.current_frame()) doc.set_frame(frame_at(mx));
        if (view.dragged_key >= 0.0f) view.drag_to = frame_at(mx);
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
        std::snprintf(text, sizeof text, "%.1f %.1f %.1f", x_of(float(start)), p0.y + height * 0.5f, x_of(float(end)));
        test_hook("timeline", text);
    }
}

}  // namespace

void toggle_onion(Document& doc, OnionSettings& onion) {
    onion.on = !onion.on;
    doc.report(onion.on ? "Onion skin on: " + std::to_string(onion.before) + " ghost(s) before, " +
                                   std::to_string(onion.after) + " after, every " + std::to_string(onion.step) + " frame(s)"
                             : std::string("Onion skin off"));
}

void draw_timeline(Document& doc, TimelineView& view, OnionSettings& onion) {
    if (!doc.rig_mode()) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float left = kPanelWidth, right = kRigPanelWidth;
    ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + left, vp->WorkPos.y + vp->WorkSize.y - 26.0f - kTimelineHeight));
    ImGui::SetNextWindowSize(ImVec2(std::max(200.0f, vp->WorkSize.x - left - right), kTimelineHeight));
    ImGui::Begin("##timeline", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    draw_clip_row(doc, view);
    draw_onion_row(doc, onion);
    draw_transport_row(doc, view);
    draw_ruler(doc, view);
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
    ImGui::EndPopup();
}

void attribute_key_menu(Document& doc, int attribute) {
    if (!ImGui::BeginPopupContextItem()) return;
    if (ImGui::MenuItem("Key this attribute")) doc.key_attribute(attribute);
    if (ImGui::MenuItem("Key selected controls (S)")) doc.key_selected();
    ImGui::EndPopup();
}

}  // namespace rs
