#include "core/document/document.h"

#include "core/document/ikfk_grab.h"
#include "core/document/pose_commands.h"
#include "core/document/start_folder.h"
#include "core/fit/auto_fit.h"
#include "core/pose/pose_file.h"
#include "core/pose/pose_ops.h"
#include "core/pose/pose_transfer.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/rig/mirror_pose.h"
#include "core/skin/joint_heat.h"
#include "core/skin/rig_binding.h"
#include "core/skin/rig_skinning.h"
#include "core/skin/skinning.h"
#include "core/widgets/add_part.h"
#include "core/widgets/widget_groups.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace rs {

// ---- messages ----------------------------------------------------------------------------------

void Document::report(const std::string& message, bool error) {
    status_ = message;
    status_is_error_ = error;
    messages_.push_back(message);
}

void Document::show_status(const std::string& message) {
    status_ = message;
    status_is_error_ = false;
}

void Document::log(const std::string& message) { messages_.push_back(message); }

// ---- the scene and its files -------------------------------------------------------------------

void Document::adopt(Scene next) {
    weights_job_.reset();  // the job reads the old mesh: stop it before it goes
    weights_.reset();
    paint_ = PaintSession{};
    scene_ = std::move(next);
    ++revisions_.mesh;
    ++revisions_.weights;
    history_.clear();
    rig_.reset();
    rig_mode_ = false;
    control_selection_.clear();
    guide_context_ = make_guide_context(scene_.mesh);
    defaults_ = default_widgets(scene_);
    checks_dirty_ = true;
    update_checks();
}

bool Document::open(const std::string& path, const OpenOptions& options) {
    try {
        adopt(open_scene(path, options));
    } catch (const std::exception& e) {
        report(e.what(), true);  // the current scene stays as it was
        return false;
    }
    dirty_ = false;
    anim_ = AnimSession{};
    anim_.clip = scene_.project.clips.empty() ? -1 : 0;
    if (anim_.clip >= 0) anim_.frame = float(scene_.project.clips[0].start);
    std::string fit_note;  // why the fit was skipped (a sphere, a robe), and how the mesh was turned
    for (const std::string& n : scene_.fit.notes) {
        if (n.rfind("fit skipped", 0) == 0) fit_note += "; " + n;
        if (n.rfind("read +Z up", 0) == 0 || n.rfind("turned ", 0) == 0) fit_note += "; " + n.substr(0, n.find(" ("));
    }
    report("Opened " + path + " (" + std::to_string(scene_.mesh.vertex_count()) + " vertices, template " +
           scene_.project.template_name + ")" + fit_note);
    if (!scene_.project.pose.controls.empty() && build_rig()) dirty_ = false;
    return true;
}

bool Document::turn_character(int quarter_turns) {
    return refit_character([&] { return turn_scene(scene_, quarter_turns); });
}

bool Document::reread_character(const Axes& axes) {
    return refit_character([&] { return reread_scene(scene_, axes); });
}

bool Document::refit_character(const std::function<Scene()>& refitted) {
    try {
        adopt(refitted());
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    dirty_ = true;
    std::string note = scene_.fit.notes.front();  // what was done by hand, then how the shape turned it
    note[0] = char(std::toupper(static_cast<unsigned char>(note[0])));
    for (size_t i = 1; i < scene_.fit.notes.size(); ++i)
        if (scene_.fit.notes[i].rfind("turned ", 0) == 0) note += "; " + scene_.fit.notes[i].substr(0, scene_.fit.notes[i].find(" ("));
    report(note + "; earlier widget edits cannot be undone");
    return true;
}

std::string Document::suggested_save_path() const {
    const fs::path folder(start_folder(scene_));  // the project's folder, or home when not writable
    if (!scene_.project_path.empty()) return (folder / fs::path(scene_.project_path).filename()).string();
    return (folder / (fs::path(scene_.project.mesh_path).stem().string() + ".rig.json")).string();
}

bool Document::save() {
    if (scene_.project_path.empty()) return false;
    return save_as(scene_.project_path);
}

bool Document::save_as(const std::string& path) {
    std::string target = path;
    if (!is_project_path(target)) target += ".rig.json";
    capture_project_pose();
    capture_project_weights();
    try {
        save_project(scene_.project, target);
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    scene_.project_path = target;
    dirty_ = false;
    report("Saved " + target);
    return true;
}

std::string Document::autosave_path() {
    const char* state = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    const fs::path dir = state && *state ? fs::path(state) / "rigstudio"
                                         : fs::path(home && *home ? home : "/tmp") / ".local/state/rigstudio";
    return (dir / "autosave.rig.json").string();
}

void Document::autosave() {
    if (autosaved_) return;
    try {
        fs::create_directories(fs::path(autosave_path()).parent_path());
        capture_project_pose();
        capture_project_weights();
        save_project(scene_.project, autosave_path());
        autosaved_ = true;
    } catch (const std::exception& e) {
        report(std::string("autosave failed: ") + e.what(), true);
    }
}

// ---- widgets -----------------------------------------------------------------------------------

void Document::widgets_edited() {
    checks_dirty_ = true;
    dirty_ = true;
    autosaved_ = false;
}

void Document::begin_edit() {
    if (!edit_start_) edit_start_ = scene_.project.widgets;
}

void Document::move_widget(int index, const glm::vec3& position) {
    if (index < 0 || index >= int(scene_.project.widgets.size())) return;
    scene_.project.widgets.move(index, position);
    set_locked(scene_.project.widgets, index, true);  // placed by the user: Auto-fit keeps it
    widgets_edited();
}

void Document::end_edit() {
    if (!edit_start_) return;
    history_.push({*edit_start_, scene_.fit}, {scene_.project.widgets, scene_.fit});
    edit_start_.reset();
}

void Document::set_widget_position(int index, const glm::vec3& position) {
    begin_edit();
    move_widget(index, position);
    end_edit();
}

void Document::mirror_now(Side from) {
    begin_edit();
    scene_.project.widgets.mirror_now(from);
    widgets_edited();
    end_edit();
    report(from == Side::Left ? "Mirrored left to right" : "Mirrored right to left");
}

void Document::set_mirror(bool enabled) {
    begin_edit();
    scene_.project.widgets.mirror.enabled = enabled;
    dirty_ = true;
    autosaved_ = false;
    end_edit();
}

// As before the document existed: a live option, not an undo step (same_widgets compares it).
void Document::set_centre_on_plane(bool keep) { scene_.project.widgets.mirror.centre_on_plane = keep; }

void Document::set_xray(bool xray) { scene_.project.options.xray = xray; }

void Document::add_part(const std::string& part_template, const std::string& parent, const std::string& tag) {
    try {
        const WidgetTemplate part = load_template(template_path(part_template));
        WidgetSet next = scene_.project.widgets;
        rs::add_part(next, part, parent, tag, scene_.bounds);
        history_.push({scene_.project.widgets, scene_.fit}, {next, scene_.fit});
        scene_.project.widgets = std::move(next);
        widgets_edited();
        report("Added " + part_template + " under " + parent);
    } catch (const std::exception& e) {
        report(e.what(), true);
    }
}

void Document::replace_widgets(WidgetSet next, const std::string& message, std::optional<FitReport> fit) {
    end_edit();
    if (!fit) fit = scene_.fit;
    history_.push({scene_.project.widgets, scene_.fit}, {next, *fit});
    scene_.project.widgets = std::move(next);
    scene_.fit = std::move(*fit);
    widgets_edited();
    report(message);
}

void Document::move_widgets(const std::vector<int>& moving, const glm::vec3& delta) {
    if (!edit_start_) return;
    rs::move_widgets(scene_.project.widgets, *edit_start_, moving, delta);
    for (int i : moving) set_locked(scene_.project.widgets, i, true);  // placed by the user: Auto-fit keeps them
    widgets_edited();
}

void Document::transform_widgets(const std::vector<int>& moving, const glm::mat4& transform) {
    if (!edit_start_) return;
    rs::transform_widgets(scene_.project.widgets, *edit_start_, moving, transform);
    for (int i : moving) set_locked(scene_.project.widgets, i, true);
    widgets_edited();
}

void Document::cancel_edit() {
    if (!edit_start_) return;
    scene_.project.widgets = std::move(*edit_start_);
    edit_start_.reset();
    checks_dirty_ = true;
}

void Document::remove_widgets(const std::vector<int>& selected) {
    WidgetSet next = scene_.project.widgets;
    const std::vector<std::string> removed = rs::remove_widgets(next, selected);
    if (removed.empty()) return;
    end_edit();
    history_.push({scene_.project.widgets, scene_.fit}, {next, scene_.fit});
    scene_.project.widgets = std::move(next);
    widgets_edited();
    report("Removed " + std::to_string(removed.size()) + " widget" + (removed.size() == 1 ? "" : "s") + " (" +
           removed.front() + (removed.size() > 1 ? " and below" : "") + "); Add part brings a part back");
}

void Document::update_checks() {
    if (!checks_dirty_) return;
    checks_ = check_guides(scene_.project.widgets, guide_context_ ? &*guide_context_ : nullptr, scene_.bounds,
                           defaults_.size() ? &defaults_ : nullptr);
    checks_dirty_ = false;
}

// A key edit undone or redone: its clips and pose back, the current clip kept in range (undoing a
// new or duplicated clip removes the last one).
void Document::restore_key_state(KeyState&& state) {
    scene_.project.clips = std::move(state.clips), pose_ = std::move(state.pose), dirty_ = true, autosaved_ = false;
    anim_.clip = std::min(anim_.clip, int(scene_.project.clips.size()) - 1);
    if (anim_.clip < 0 && !scene_.project.clips.empty()) anim_.clip = 0;
}

void Document::undo() {
    if (paint_mode()) {
        end_stroke();
        if (weights_) {
            if (const WeightsStep* step = paint_.history.undo(*weights_)) {
                weights_changed();
                report("Undo: " + step->what);
            }
        }
        return;
    }
    if (rig_mode()) {
        end_pose_edit();
        if (anim_.undo_is_key.empty()) return;
        const bool key = anim_.undo_is_key.back();
        KeyState state{scene_.project.clips, pose_};
        if (key ? anim_.history.undo(state) : pose_history_.undo(pose_)) {
            if (key) restore_key_state(std::move(state));
            anim_.undo_is_key.pop_back();
            anim_.redo_is_key.push_back(key);
            pose_changed();
            report(key ? "Undo (keys)" : "Undo");
        }
        return;
    }
    end_edit();
    checks_dirty_ = true;
    if (WidgetsState state{scene_.project.widgets, scene_.fit}; history_.undo(state)) {
        scene_.project.widgets = std::move(state.widgets), scene_.fit = std::move(state.fit);
        dirty_ = true;
        autosaved_ = false;
        report("Undo");
    }
}

void Document::redo() {
    if (paint_mode()) {
        end_stroke();
        if (weights_) {
            if (const WeightsStep* step = paint_.history.redo(*weights_)) {
                weights_changed();
                report("Redo: " + step->what);
            }
        }
        return;
    }
    if (rig_mode()) {
        end_pose_edit();
        if (anim_.redo_is_key.empty()) return;
        const bool key = anim_.redo_is_key.back();
        KeyState state{scene_.project.clips, pose_};
        if (key ? anim_.history.redo(state) : pose_history_.redo(pose_)) {
            if (key) restore_key_state(std::move(state));
            anim_.redo_is_key.pop_back();
            anim_.undo_is_key.push_back(key);
            pose_changed();
            report(key ? "Redo (keys)" : "Redo");
        }
        return;
    }
    end_edit();
    checks_dirty_ = true;
    if (WidgetsState state{scene_.project.widgets, scene_.fit}; history_.redo(state)) {
        scene_.project.widgets = std::move(state.widgets), scene_.fit = std::move(state.fit);
        dirty_ = true;
        autosaved_ = false;
        report("Redo");
    }
}

// ---- the rig -----------------------------------------------------------------------------------

bool Document::build_rig() {
    try {
        RigBuildOutput out = build_scene_rig(scene_);
        capture_project_weights();  // painted weights carry over to the new build by joint name
        // The pose carries over to the new rig by control names (from the project on first build).
        const NamedPose kept = rig_ ? capture_pose(*rig_, pose_) : scene_.project.pose;
        rig_ = std::move(out.result.rig);
        pose_ = pose_from_names(kept);
        pose_history_.clear();
        anim_.history.clear();
        anim_.undo_is_key.clear();
        anim_.redo_is_key.clear();
        pose_edit_start_.reset();
        pick_walk_table_ = make_pick_walk_table(*rig_);
        ++revisions_.rig;
        control_selection_.clear();
        rig_state_.resize(*rig_);
        inverse_bind_ = inverse_bind_matrices(rig_->skeleton);
        rig_mode_ = true;
        checks_ = out.checks;
        heat_joint_ = -1;
        ++revisions_.heat;
        paint_.stroke_start.reset();
        paint_.history.clear();
        paint_.automatic.reset();
        paint_.locks.locked.clear();
        paint_.bone_mirror = joint_twins(rig_->skeleton);
        weights_.reset();
        ++revisions_.weights;
        // Until the new weights arrive the skin is the rest mesh (uploaded when skinning on the CPU).
        skinned_positions_ = scene_.mesh.positions;
        skinned_normals_ = scene_.mesh.normals;
        if (dual_quaternion_) ++revisions_.skinned;
        pose_changed();
        start_weights();
        report("Built the rig: " + std::to_string(rig_->skeleton.joints.size()) + " joints, " +
               std::to_string(rig_->controls.size()) + " controls, " + std::to_string(rig_->modules.size()) +
               " modules in " + std::to_string(int(out.timings_ms["build"] + 0.5)) + " ms");
        return true;
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
}

void Document::edit_widgets() {
    rig_mode_ = false;
    ++revisions_.heat;
    if (dual_quaternion_) show_rest_mesh();  // widgets are fitted on the rest mesh
    report("Editing widgets: Build Rig (B) rebuilds from them");
}

void Document::show_rig() {
    if (!rig_) return;
    rig_mode_ = true;
    ++revisions_.heat;
    pose_changed();
}

void Document::show_rest_mesh() {
    skinned_positions_ = scene_.mesh.positions;
    skinned_normals_ = scene_.mesh.normals;
    ++revisions_.skinned;
}

void Document::set_teach_switches(const TeachSwitches& switches) {
    teach_switches_ = switches;
    pose_changed();
}

EvaluateOptions Document::teach_options() const { return teach_.options(); }

void Document::pose_changed(bool frame_change) {
    if (!rig_) return;
    if (!frame_change) ++revisions_.animation;  // a frame change only resamples the same keys
    teach_ = TeachEvaluation(*rig_, teach_switches_);  // the rig may be new: its attributes' mask again
    evaluate(*rig_, pose_, rig_state_, teach_.options());
    skin_matrices_.resize(rig_->skeleton.joints.size());
    rig_skinning_matrices(*rig_, rig_state_, inverse_bind_, skin_matrices_);
    ++revisions_.pose;
    if (dual_quaternion_ && weights_) {  // volume-keeping twists, skinned here and uploaded
        skinned_positions_.resize(scene_.mesh.vertex_count());
        skinned_normals_.resize(scene_.mesh.vertex_count());
        skin_dual_quaternion(*weights_, skin_matrices_, scene_.mesh.positions, scene_.mesh.normals, skinned_positions_,
                             skinned_normals_);
        ++revisions_.skinned;
    }
}

// ---- skin weights ------------------------------------------------------------------------------

void Document::start_weights() {
    weights_job_.reset();  // cancels and joins a job still running
    if (rig_) weights_job_ = std::make_unique<WeightsJob>(scene_.mesh, rig_->skeleton);
}

void Document::cancel_weights() {
    if (weights_job_) weights_job_->cancel();
}

void Document::stop_weights() { weights_job_.reset(); }

void Document::poll_weights() {
    if (!weights_job_ || !weights_job_->done()) return;
    WeightsJob::Result r = weights_job_->take();
    weights_job_.reset();
    if (!r.weights) return report("Skin weights: " + r.error, !r.cancelled);
    arrive_weights(std::move(*r.weights));
    std::string how;
    for (const PieceReport& p : r.report.pieces)
        how += (how.empty() ? "" : ", ") + p.method + (p.reason.empty() ? "" : " (" + p.reason + ")") +
               (p.moves_with.empty() ? "" : " moving wholly with " + p.moves_with);
    report("Skin weights ready: " + std::to_string(weights_->vertex_count()) + " vertices; pieces: " + how);
}

void Document::set_dual_quaternion(bool on) {
    dual_quaternion_ = on;
    pose_changed();
    if (!on) show_rest_mesh();  // back to the GPU's linear blend over the rest mesh
}

void Document::show_heat(int joint) {
    heat_joint_ = joint;
    ++revisions_.heat;
}

std::vector<float> Document::heat() const {
    if (!rig_mode() || !weights_) return {};
    return joint_heat(*weights_, heat_joint_);
}

// ---- posing ------------------------------------------------------------------------------------

void Document::select_control(int control, SelectMode mode) {
    if (!rig_ || control >= int(rig_->controls.size())) return;
    std::vector<int>& sel = control_selection_;
    const bool was_selected = std::find(sel.begin(), sel.end(), control) != sel.end();
    if (mode == SelectMode::Replace) sel.clear();
    else sel.erase(std::remove(sel.begin(), sel.end(), control), sel.end());
    // The last is the active control; Ctrl+click on a selected control deselects it.
    if (control >= 0 && !(mode == SelectMode::Toggle && was_selected)) sel.push_back(control);
    const int active = active_control();
    if (active >= 0) status_ = "Selected " + rig_->controls[active].name;
    log(active >= 0 ? "selected " + rig_->controls[active].name : "selection cleared");
}

bool Document::grab_control(int control, SelectMode mode) {
    select_control(control, mode);
    if (!rig_ || control < 0 || !control_inactive(*rig_, pose_, control)) return false;
    const RigModule* limb = limb_owning_control(*rig_, control);
    if (anim_.auto_key && rig_mode()) {  // matched and keyed (core/document/document_pose_keys.cpp)
        switch_limb_keyed(*limb, rig_->controls[control].name + " was inactive");
        return true;
    }
    bool to_fk = false;
    const RigPose next = switched_ikfk(*rig_, pose_, *limb, &to_fk);
    set_pose(next, limb->name + (to_fk ? " switched to FK (matched): " : " switched to IK (matched): ") +
                       rig_->controls[control].name + " was inactive");
    return true;
}

void Document::walk(WalkDirection direction) {
    if (!rig_ || active_control() < 0) return;
    select_control(pick_walk(pick_walk_table_, active_control(), direction));
}

const RigModule* Document::active_limb() const { return rig_ ? limb_of_control(*rig_, active_control()) : nullptr; }

void Document::begin_pose_edit() {
    if (!pose_edit_start_) pose_edit_start_ = pose_;
}

void Document::edit_pose(const RigPose& next) {
    if (!rig_) return;
    pose_ = next;
    pose_changed();
}

void Document::end_pose_edit() {
    if (!pose_edit_start_) return;
    if (anim_.auto_key && rig_ && !same_pose(*pose_edit_start_, pose_)) {  // the edit and its keys, one step
        const RigPose start = *std::exchange(pose_edit_start_, std::nullopt);
        return auto_key_edit(start);
    }
    if (pose_history_.push(*pose_edit_start_, pose_)) note_rig_step(false);
    if (!same_pose(*pose_edit_start_, pose_)) {
        dirty_ = true;
        autosaved_ = false;
    }
    pose_edit_start_.reset();
}

void Document::set_pose(const RigPose& next, const std::string& what) {
    if (!rig_) return;
    end_pose_edit();
    if (anim_.auto_key && rig_mode() && !same_pose(pose_, next)) {
        const RigPose start = std::exchange(pose_, next);
        pose_changed();
        auto_key_edit(start);
        return report(what);
    }
    if (pose_history_.push(pose_, next)) note_rig_step(false);
    pose_ = next;
    dirty_ = true;
    autosaved_ = false;
    pose_changed();
    report(what);
}

void Document::reset_selected_controls() {
    if (!rig_ || control_selection_.empty()) return;
    RigPose next = pose_;
    reset_controls(*rig_, next, control_selection_);
    set_pose(next, "Reset " + std::to_string(control_selection_.size()) + " control(s) to rest");
}

void Document::reset_all_controls() {
    if (rig_) set_pose(rest_pose(*rig_), "Reset every control to rest");
}

bool Document::switch_ikfk() {
    const RigModule* limb = active_limb();
    if (!limb || limb->limb.ikfk < 0) {
        report("IK/FK switch: select a control of an arm or a leg", true);
        return false;
    }
    if (anim_.auto_key && rig_mode()) {  // matched and keyed (core/document/document_pose_keys.cpp)
        switch_limb_keyed(*limb, "");
        return true;
    }
    bool to_fk = false;
    const RigPose next = switched_ikfk(*rig_, pose_, *limb, &to_fk);
    set_pose(next, limb->name + (to_fk ? " switched to FK (matched)" : " switched to IK (matched)"));
    return true;
}

void Document::mirror_current_pose() {
    if (rig_) set_pose(mirror_pose(*rig_, pose_), "Mirrored the pose");
}

RigPose Document::pose_from_names(const NamedPose& named) {
    TransferReport r;
    const NamedPose known = transfer_pose(named, *rig_, *rig_, &r);  // same character: scale 1, drops what is gone
    if (!r.missing_controls.empty() || !r.missing_attributes.empty())
        report("The pose names " + std::to_string(r.missing_controls.size() + r.missing_attributes.size()) +
               " control(s) or attribute(s) this rig does not have: skipped", true);
    return resolve_pose(*rig_, known, "pose");
}

void Document::capture_project_pose() {
    if (rig_) scene_.project.pose = capture_pose(*rig_, pose_);
}

// ---- the pose library --------------------------------------------------------------------------

void Document::library_changed() {
    dirty_ = true;
    autosaved_ = false;
}

void Document::apply_library_pose(int index, bool mirrored, float weight, bool selected_only) {
    if (!rig_ || index < 0 || index >= int(scene_.project.library.size())) return;
    if (selected_only && control_selection_.empty()) return report("Select the controls that should take the pose", true);
    if (anim_.auto_key && rig_mode()) return apply_library_pose_as_key(index, mirrored, weight, selected_only);
    const LibraryPose& entry = scene_.project.library[index];
    RigPose target = pose_from_names(entry.pose);
    if (mirrored) target = mirror_pose(*rig_, target);
    const RigPose blended = blend_poses(*rig_, pose_, target, weight);
    const RigPose next = selected_only ? with_controls_from(*rig_, pose_, blended, control_selection_) : blended;
    set_pose(next, "Applied pose '" + entry.name + "'" + (mirrored ? " mirrored" : "") +
                       (weight < 1.0f ? " at " + std::to_string(int(weight * 100.0f + 0.5f)) + "%" : "") +
                       (selected_only ? " to " + std::to_string(control_selection_.size()) + " control(s)" : ""));
}

void Document::add_library_pose(const std::string& name, std::string thumbnail_png) {
    if (!rig_) return;
    const std::string unique = unique_pose_name(scene_.project.library, name);
    scene_.project.library.push_back({unique, capture_pose(*rig_, pose_), std::move(thumbnail_png)});
    library_changed();
    report("Saved pose '" + unique + "' to the library");
}

void Document::delete_library_pose(int index) {
    if (index < 0 || index >= int(scene_.project.library.size())) return;
    report("Deleted pose '" + scene_.project.library[index].name + "'");
    scene_.project.library.erase(scene_.project.library.begin() + index);
    library_changed();
}

bool Document::import_poses(const std::string& path) {
    if (!rig_) return false;
    std::string message;
    try {
        std::vector<LibraryPose> incoming = read_library_poses(*rig_, path, &message);
        for (LibraryPose& p : incoming) scene_.project.library.push_back(std::move(p));
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    report(message);
    library_changed();
    return true;
}

bool Document::export_pose(const std::string& path) {
    if (!rig_) return false;
    try {
        save_pose(*rig_, pose_, path);
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    report("Wrote pose " + path);
    return true;
}

}  // namespace rs
