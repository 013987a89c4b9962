#include "ui/editor.h"

#include "core/base/input_error.h"
#include "core/project/scene_rig.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"
#include "core/widgets/add_part.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace rs {

void Editor::report(const std::string& message, bool error) {
    status = message;
    status_is_error = error;
    messages.push_back(message);
}

bool Editor::open(const std::string& path, const OpenOptions& options) {
    try {
        Scene next = open_scene(path, options);
        weights_job.reset();  // the job reads the old mesh: stop it before it goes
        weights.reset();
        scene = std::move(next);
    } catch (const std::exception& e) {
        report(e.what(), true);  // the current scene stays as it was
        return false;
    }
    selected = -1;
    dirty = false;
    mesh_changed = true;
    history_.clear();
    rig.reset();
    rig_mode = false;
    selected_control = -1;
    control_selection.clear();
    guide_context_ = make_guide_context(scene.mesh);
    defaults_ = default_widgets(scene);
    checks_dirty_ = true;
    update_checks();
    camera.set_view(View::Persp);
    frame_all();
    report("Opened " + path + " (" + std::to_string(scene.mesh.vertex_count()) + " vertices, template " +
           scene.project.template_name + ")");
    // A project saved while posing reopens posed: the rig is rebuilt and given its pose.
    if (!scene.project.pose.controls.empty() && build_rig()) dirty = false;
    return true;
}

std::string Editor::suggested_save_path() const {
    if (!scene.project_path.empty()) return scene.project_path;
    const fs::path mesh(scene.project.mesh_path);
    return (mesh.parent_path() / (mesh.stem().string() + ".rig.json")).string();
}

bool Editor::save() {
    if (scene.project_path.empty()) return false;
    return save_as(scene.project_path);
}

bool Editor::save_as(const std::string& path) {
    std::string target = path;
    if (!is_project_path(target)) target += ".rig.json";
    capture_project_pose();
    try {
        save_project(scene.project, target);
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
    scene.project_path = target;
    dirty = false;
    report("Saved " + target);
    return true;
}

std::string Editor::autosave_path() {
    const char* state = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    const fs::path dir = state && *state ? fs::path(state) / "rigstudio"
                                         : fs::path(home && *home ? home : "/tmp") / ".local/state/rigstudio";
    return (dir / "autosave.rig.json").string();
}

void Editor::autosave() {
    if (autosaved_) return;
    try {
        fs::create_directories(fs::path(autosave_path()).parent_path());
        capture_project_pose();
        save_project(scene.project, autosave_path());
        autosaved_ = true;
    } catch (const std::exception& e) {
        report(std::string("autosave failed: ") + e.what(), true);
    }
}

void Editor::begin_edit() {
    if (!edit_start_) edit_start_ = scene.project.widgets;
}

void Editor::move_widget(int index, const glm::vec3& position) {
    if (index < 0 || index >= int(scene.project.widgets.size())) return;
    scene.project.widgets.move(index, position);
    checks_dirty_ = true;
    dirty = true;
    autosaved_ = false;
}

void Editor::end_edit() {
    if (!edit_start_) return;
    history_.push(*edit_start_, scene.project.widgets);
    edit_start_.reset();
}

void Editor::set_widget_position(int index, const glm::vec3& position) {
    begin_edit();
    move_widget(index, position);
    end_edit();
}

void Editor::mirror_now(Side from) {
    begin_edit();
    scene.project.widgets.mirror_now(from);
    checks_dirty_ = true;
    dirty = true;
    autosaved_ = false;
    end_edit();
    report(from == Side::Left ? "Mirrored left to right" : "Mirrored right to left");
}

void Editor::set_mirror(bool enabled) {
    begin_edit();
    scene.project.widgets.mirror.enabled = enabled;
    dirty = true;
    autosaved_ = false;
    end_edit();
}

void Editor::add_part(const std::string& part_template, const std::string& parent, const std::string& tag) {
    try {
        const WidgetTemplate part = load_template(template_path(part_template));
        WidgetSet next = scene.project.widgets;
        rs::add_part(next, part, parent, tag, scene.bounds);
        history_.push(scene.project.widgets, next);
        scene.project.widgets = std::move(next);
        checks_dirty_ = true;
        dirty = true;
        autosaved_ = false;
        report("Added " + part_template + " under " + parent);
    } catch (const std::exception& e) {
        report(e.what(), true);
    }
}

void Editor::undo() {
    if (rig_mode && rig) {
        end_pose_edit();
        if (pose_history_.undo(pose)) {
            pose_changed();
            report("Undo");
        }
        return;
    }
    end_edit();
    checks_dirty_ = true;
    if (history_.undo(scene.project.widgets)) {
        dirty = true;
        autosaved_ = false;
        report("Undo");
    }
    if (selected >= int(scene.project.widgets.size())) selected = -1;
}

void Editor::redo() {
    if (rig_mode && rig) {
        end_pose_edit();
        if (pose_history_.redo(pose)) {
            pose_changed();
            report("Redo");
        }
        return;
    }
    end_edit();
    checks_dirty_ = true;
    if (history_.redo(scene.project.widgets)) {
        dirty = true;
        autosaved_ = false;
        report("Redo");
    }
    if (selected >= int(scene.project.widgets.size())) selected = -1;
}

bool Editor::build_rig() {
    try {
        RigBuildOutput out = build_scene_rig(scene);
        // The pose carries over to the new rig by control names (from the project on first build).
        const NamedPose kept = rig ? capture_pose(*rig, pose) : scene.project.pose;
        rig = std::move(out.result.rig);
        pose = pose_from_names(kept);
        pose_history_.clear();
        pose_edit_start_.reset();
        pick_walk_table = make_pick_walk_table(*rig);
        ++rig_generation;
        control_selection.clear();
        rig_state.resize(*rig);
        inverse_bind = inverse_bind_matrices(rig->skeleton);
        rig_mode = true;
        checks = out.checks;
        selected_control = -1;
        heat_joint = -1;
        heat_changed = true;
        weights.reset();
        skinned_positions = scene.mesh.positions;  // until the new weights arrive: the rest mesh
        skinned_normals = scene.mesh.normals;
        vertices_changed = dual_quaternion;
        pose_changed();
        start_weights();
        report("Built the rig: " + std::to_string(rig->skeleton.joints.size()) + " joints, " +
               std::to_string(rig->controls.size()) + " controls, " + std::to_string(rig->modules.size()) +
               " modules in " + std::to_string(int(out.timings_ms["build"] + 0.5)) + " ms");
        return true;
    } catch (const std::exception& e) {
        report(e.what(), true);
        return false;
    }
}

Editor::WeightsJob::~WeightsJob() {
    cancel = true;
    if (thread.joinable()) thread.join();
}

void Editor::start_weights() {
    weights_job.reset();  // cancels and joins a job still running
    if (!rig) return;
    auto job = std::make_unique<WeightsJob>();
    WeightsJob* j = job.get();
    const Mesh* mesh = &scene.mesh;
    const Skeleton skeleton = rig->skeleton;
    j->thread = std::thread([j, mesh, skeleton] {
        try {
            WeightOptions options;
            options.progress = [j](float f) { j->progress = f; };
            options.cancel = &j->cancel;
            j->result = bind_skin(*mesh, skeleton, options, &j->report);
        } catch (const std::exception& e) {
            j->error = e.what();
        }
        j->done = true;
    });
    weights_job = std::move(job);
}

void Editor::cancel_weights() {
    if (weights_job) weights_job->cancel = true;
}

void Editor::poll_weights() {
    if (!weights_job || !weights_job->done) return;
    weights_job->thread.join();
    if (weights_job->error.empty()) {
        weights = std::move(weights_job->result);
        weights_changed = true;
        pose_changed();
        heat_changed = true;
        std::string how;
        for (const PieceReport& p : weights_job->report.pieces)
            how += (how.empty() ? "" : ", ") + p.method + (p.reason.empty() ? "" : " (" + p.reason + ")");
        report("Skin weights ready: " + std::to_string(weights->vertex_count()) + " vertices; pieces: " + how);
    } else {
        report("Skin weights: " + weights_job->error, weights_job->error != WeightsCancelled().what());
    }
    weights_job.reset();
}

void Editor::pose_changed() {
    if (!rig) return;
    evaluate(*rig, pose, rig_state);
    skin_matrices.resize(rig->skeleton.joints.size());
    for (size_t j = 0; j < skin_matrices.size(); ++j) skin_matrices[j] = joint_world(*rig, rig_state, int(j)) * inverse_bind[j];
    if (dual_quaternion && weights) {  // volume-keeping twists, skinned here and uploaded
        skinned_positions.resize(scene.mesh.vertex_count());
        skinned_normals.resize(scene.mesh.vertex_count());
        skin_dual_quaternion(*weights, skin_matrices, scene.mesh.positions, scene.mesh.normals, skinned_positions, skinned_normals);
        vertices_changed = true;
    }
}

std::vector<float> Editor::heat_of(int joint) const {
    std::vector<float> heat;
    if (!weights || joint < 0) return heat;
    heat.assign(weights->vertex_count(), 0.0f);
    for (size_t v = 0; v < heat.size(); ++v)
        for (int i = 0; i < weights->slots; ++i)
            if (weights->bones[v * weights->slots + i] == joint) heat[v] += weights->weights[v * weights->slots + i];
    return heat;
}

void Editor::edit_widgets() {
    rig_mode = false;
    heat_changed = true;
    if (dual_quaternion) {  // widgets are fitted on the rest mesh
        skinned_positions = scene.mesh.positions;
        skinned_normals = scene.mesh.normals;
        vertices_changed = true;
    }
    report("Editing widgets: Build Rig (B) rebuilds from them");
}

void Editor::update_checks() {
    if (!checks_dirty_) return;
    checks = check_guides(scene.project.widgets, guide_context_ ? &*guide_context_ : nullptr, scene.bounds,
                          defaults_.size() ? &defaults_ : nullptr);
    checks_dirty_ = false;
}

void Editor::frame_all() { camera.frame(scene.bounds); }

void Editor::frame_selected() {
    const bool control = rig_mode && rig && selected_control >= 0;
    if (!control && selected < 0) return frame_all();
    const glm::vec3 s = scene.bounds.size();
    camera.target = control ? glm::vec3(rig_state.world[rig->controls[selected_control].node][3])
                            : scene.project.widgets.widgets[selected].position;
    camera.distance = std::max({s.x, s.y, s.z}) * 0.6f;
}

void Editor::set_view(View view) {
    camera.set_view(view);
    frame_all();
}

}  // namespace rs
