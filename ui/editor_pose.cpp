// The editor's posing commands: selection, pick-walk, undoable pose edits, reset, IK/FK
// switching, mirroring and the pose library.
#include "ui/editor.h"

#include "core/pose/pose_file.h"
#include "core/pose/pose_ops.h"
#include "core/pose/pose_transfer.h"
#include "core/project/scene_rig.h"
#include "core/rig/ikfk_match.h"
#include "core/rig/mirror_pose.h"

#include <algorithm>
#include <filesystem>

namespace rs {

void Editor::select_control(int control, SelectMode mode) {
    if (!rig || control >= int(rig->controls.size())) return;
    std::vector<int>& sel = control_selection;
    const bool was_selected = std::find(sel.begin(), sel.end(), control) != sel.end();
    if (mode == SelectMode::Replace) sel.clear();
    else sel.erase(std::remove(sel.begin(), sel.end(), control), sel.end());
    // The last is the active control; Ctrl+click on a selected control deselects it.
    if (control >= 0 && !(mode == SelectMode::Toggle && was_selected)) sel.push_back(control);
    selected_control = sel.empty() ? -1 : sel.back();
    if (selected_control >= 0) status = "Selected " + rig->controls[selected_control].name;
    messages.push_back(selected_control >= 0 ? "selected " + rig->controls[selected_control].name : "selection cleared");
}

void Editor::walk(WalkDirection direction) {
    if (!rig || selected_control < 0) return;
    select_control(pick_walk(pick_walk_table, selected_control, direction));
}

void Editor::begin_pose_edit() {
    if (!pose_edit_start_) pose_edit_start_ = pose;
}

void Editor::end_pose_edit() {
    if (!pose_edit_start_) return;
    pose_history_.push(*pose_edit_start_, pose);
    if (!same_pose(*pose_edit_start_, pose)) {
        dirty = true;
        autosaved_ = false;
    }
    pose_edit_start_.reset();
}

void Editor::set_pose(const RigPose& next, const std::string& what) {
    if (!rig) return;
    end_pose_edit();
    pose_history_.push(pose, next);
    pose = next;
    dirty = true;
    autosaved_ = false;
    pose_changed();
    report(what);
}

void Editor::reset_selected_controls() {
    if (!rig || control_selection.empty()) return;
    RigPose next = pose;
    reset_controls(*rig, next, control_selection);
    set_pose(next, "Reset " + std::to_string(control_selection.size()) + " control(s) to rest");
}

void Editor::reset_all_controls() {
    if (rig) set_pose(rest_pose(*rig), "Reset every control to rest");
}

const RigModule* Editor::active_limb() const {
    if (!rig || selected_control < 0) return nullptr;
    const RigControl& c = rig->controls[selected_control];
    const RigModule* hand_arm = nullptr;
    for (const RigModule& m : rig->modules) {
        if (m.name == c.module && m.is_limb()) return &m;
        // A hand's controls switch the arm they sit on.
        if (m.is_limb() && m.side == c.side && (m.type == "arm" || m.type == "frontLeg") && c.module.find("hand") != std::string::npos)
            hand_arm = &m;
    }
    return hand_arm;
}

bool Editor::switch_ikfk() {
    const RigModule* limb = active_limb();
    if (!limb || limb->limb.ikfk < 0) {
        report("IK/FK switch: select a control of an arm or a leg", true);
        return false;
    }
    const int module = int(limb - rig->modules.data());
    const bool to_fk = pose.attributes[limb->limb.ikfk] > 50.0f;
    RigPose next = pose;
    RigState scratch;
    scratch.resize(*rig);
    if (to_fk) switch_to_fk(*rig, next, scratch, module);
    else switch_to_ik(*rig, next, scratch, module);
    set_pose(next, limb->name + (to_fk ? " switched to FK (matched)" : " switched to IK (matched)"));
    return true;
}

void Editor::mirror_current_pose() {
    if (rig) set_pose(mirror_pose(*rig, pose), "Mirrored the pose");
}

RigPose Editor::pose_from_names(const NamedPose& named) {
    TransferReport r;
    const NamedPose known = transfer_pose(named, *rig, *rig, &r);  // same character: scale 1, drops what is gone
    if (!r.missing_controls.empty() || !r.missing_attributes.empty())
        report("The pose names " + std::to_string(r.missing_controls.size() + r.missing_attributes.size()) +
               " control(s) or attribute(s) this rig does not have: skipped", true);
    return resolve_pose(*rig, known, "pose");
}

void Editor::apply_library_pose(int index, bool mirrored, float weight, bool selected_only) {
    if (!rig || index < 0 || index >= int(scene.project.library.size())) return;
    if (selected_only && control_selection.empty()) return report("Select the controls that should take the pose", true);
    const LibraryPose& entry = scene.project.library[index];
    RigPose target = pose_from_names(entry.pose);
    if (mirrored) target = mirror_pose(*rig, target);
    const RigPose blended = blend_poses(*rig, pose, target, weight);
    RigPose next = selected_only ? pose : blended;
    if (selected_only)
        for (int c : control_selection) {
            next.channels[c] = blended.channels[c];
            for (int a : rig->controls[c].attributes) next.attributes[a] = blended.attributes[a];
        }
    set_pose(next, "Applied pose '" + entry.name + "'" + (mirrored ? " mirrored" : "") +
                       (weight < 1.0f ? " at " + std::to_string(int(weight * 100.0f + 0.5f)) + "%" : "") +
                       (selected_only ? " to " + std::to_string(control_selection.size()) + " control(s)" : ""));
}

void Editor::add_library_pose(const std::string& name, std::string thumbnail_png) {
    if (!rig) return;
    std::string unique = name.empty() ? "pose" : name;
    for (int n = 2; std::any_of(scene.project.library.begin(), scene.project.library.end(),
                                [&](const LibraryPose& p) { return p.name == unique; });
         ++n)
        unique = (name.empty() ? "pose" : name) + " " + std::to_string(n);
    scene.project.library.push_back({unique, capture_pose(*rig, pose), std::move(thumbnail_png)});
    dirty = true;
    autosaved_ = false;
    report("Saved pose '" + unique + "' to the library");
}

void Editor::delete_library_pose(int index) {
    if (index < 0 || index >= int(scene.project.library.size())) return;
    report("Deleted pose '" + scene.project.library[index].name + "'");
    scene.project.library.erase(scene.project.library.begin() + index);
    dirty = true;
    autosaved_ = false;
}

bool Editor::import_poses(const std::string& path) {
    if (!rig) return false;
    try {
        if (is_project_path(path)) {  // another character: its current pose and library, transferred
            const Scene other = open_scene(path);
            const Rig from = build_scene_rig(other).result.rig;
            TransferReport r;
            std::vector<LibraryPose> incoming = other.project.library;
            if (!other.project.pose.controls.empty()) incoming.insert(incoming.begin(), {"current", other.project.pose, ""});
            for (LibraryPose& p : incoming) {
                p.pose = transfer_pose(p.pose, from, *rig, &r);
                p.thumbnail_png.clear();  // it showed the other character
                p.name += " (" + std::filesystem::path(path).stem().stem().string() + ")";
                scene.project.library.push_back(std::move(p));
            }
            report("Transferred " + std::to_string(incoming.size()) + " pose(s) from " + path + " (translations x" +
                   std::to_string(r.scale).substr(0, 5) + ")");
        } else {
            const RigPose p = load_pose(*rig, path);
            scene.project.library.push_back({std::filesystem::path(path).stem().string(), capture_pose(*rig, p), ""});
            report("Imported pose " + path);
        }
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    dirty = true;
    autosaved_ = false;
    return true;
}

bool Editor::export_pose(const std::string& path) {
    if (!rig) return false;
    try {
        save_pose(*rig, pose, path);
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    report("Wrote pose " + path);
    return true;
}

void Editor::capture_project_pose() {
    if (rig) scene.project.pose = capture_pose(*rig, pose);
}

}  // namespace rs
