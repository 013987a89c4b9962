// The Document's weight painting: strokes, commands, locks, and the painted record kept in
// the project. See core/document/document_paint.h.
#include "core/document/document.h"

#include "core/base/names.h"
#include "core/project/painted_weights.h"
#include "core/skin/mirror_weights.h"
#include "core/skin/paint_commands.h"
#include "core/skin/rig_binding.h"
#include "core/skin/skinning.h"

#include <algorithm>
#include <cstdio>

namespace rs {

std::vector<int> joint_twins(const Skeleton& skeleton) {
    const std::vector<Bone> bones = skeleton_bones(skeleton);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const Joint& j : skeleton.joints) lo = glm::min(lo, j.position()), hi = glm::max(hi, j.position());
    const float size = skeleton.joints.empty() ? 0.0f : glm::length(hi - lo);
    std::vector<int> twins = mirror_bones(bones, 1e-3f * size);
    for (size_t j = 0; j < twins.size(); ++j) {
        if (twins[j] >= 0) continue;
        const std::string other = mirror_name(skeleton.joints[j].name);
        for (size_t k = 0; k < skeleton.joints.size(); ++k)
            if (skeleton.joints[k].name == other) twins[j] = int(k);
    }
    return twins;
}

std::vector<std::string> Document::joint_names() const {
    std::vector<std::string> names;
    if (rig_)
        for (const Joint& j : rig_->skeleton.joints) names.push_back(j.name);
    return names;
}

// ---- the painted record ----------------------------------------------------------------------

void Document::capture_project_weights() {
    if (!rig_ || !weights_ || !paint_.automatic) return;  // not computed yet: the record stays as loaded
    const SkinWeights& a = *paint_.automatic;
    const bool painted = a.slots != weights_->slots || a.weights != weights_->weights || a.bones != weights_->bones;
    if (painted) scene_.project.painted = painted_weights_from(joint_names(), *weights_, &a);
    else scene_.project.painted.reset();
}

void Document::arrive_weights(SkinWeights automatic) {
    paint_.automatic = automatic;
    paint_.history.clear();
    if (scene_.project.painted) {
        std::vector<std::string> notes;
        weights_ = apply_painted_weights(*scene_.project.painted, joint_names(), automatic, &notes);
        for (const std::string& n : notes) report(n, true);
        capture_project_weights();  // what was kept, against these automatic weights
    } else {
        weights_ = std::move(automatic);
    }
    ++revisions_.weights;
    pose_changed();
    ++revisions_.heat;
}

void Document::weights_changed() {
    ++revisions_.weights;
    ++revisions_.heat;
    if (dual_quaternion_) pose_changed();  // the CPU skin reads the weights
    capture_project_weights();
    dirty_ = true;
    autosaved_ = false;
}

void Document::weights_edited(const SkinWeights& before, const std::string& what) {
    WeightsStep step = weights_step(before, *weights_, what);
    const size_t n = step.vertices.size();
    paint_.history.push(std::move(step));
    if (n == 0) return report(what + ": no vertex changed");
    weights_changed();
    report(what + ": " + std::to_string(n) + " vertices changed");
}

// ---- the mode and the brush -------------------------------------------------------------------

void Document::set_paint_mode(bool on) {
    end_stroke();
    paint_.active = on;
    ++revisions_.heat;
    if (on && !can_paint()) report("Paint Weights: build the rig and wait for its weights first", true);
    else if (on) report(std::string("Paint Weights: ") + (heat_joint_ >= 0 ? "painting " + rig_->skeleton.joints[size_t(heat_joint_)].name
                                                                            : "Shift+click the mesh to pick a joint"));
    else report("Paint Weights off");
}

const PaintSurface* Document::paint_surface() {
    if (scene_.mesh.vertex_count() == 0) return nullptr;
    if (!paint_.painter || paint_.painter_mesh != revisions_.mesh) {
        paint_.painter.emplace(make_paint_surface(scene_.mesh));
        paint_.painter_mesh = revisions_.mesh;
    }
    return &paint_.painter->surface();
}

void Document::begin_stroke() {
    if (!can_paint() || paint_.stroke_start) return;
    paint_surface();
    paint_.stroke_start = *weights_;
}

void Document::paint_dab(const Brush& brush, const Dab& dab) {
    if (!can_paint()) return;
    begin_stroke();
    const std::vector<int>& changed = paint_.painter->dab(*weights_, brush, dab, paint_.locks, paint_.bone_mirror);
    if (changed.empty()) return;
    ++revisions_.weights;  // live: the heat map and the skin follow every dab
    ++revisions_.heat;
    if (dual_quaternion_) pose_changed();
}

void Document::end_stroke() {
    if (!paint_.stroke_start) return;
    const SkinWeights before = std::move(*paint_.stroke_start);
    paint_.stroke_start.reset();
    WeightsStep step = weights_step(before, *weights_, "Paint stroke");
    if (step.empty()) return;
    const size_t n = step.vertices.size();
    paint_.history.push(std::move(step));
    weights_changed();
    report("Paint stroke: " + std::to_string(n) + " vertices changed");
}

void Document::set_joint_locked(int joint, bool locked) {
    if (!rig_ || joint < 0 || joint >= int(rig_->skeleton.joints.size())) return;
    paint_.locks.locked.resize(rig_->skeleton.joints.size(), 0);
    paint_.locks.locked[size_t(joint)] = locked;
    report((locked ? "Locked the weights of " : "Unlocked the weights of ") + rig_->skeleton.joints[size_t(joint)].name);
}

int Document::heaviest_joint(int vertex) const {
    if (!weights_ || vertex < 0 || size_t(vertex) >= weights_->vertex_count()) return -1;
    return weights_->weights[size_t(vertex) * size_t(weights_->slots)] > 0.0f ? weights_->bones[size_t(vertex) * size_t(weights_->slots)] : -1;
}

// ---- commands -----------------------------------------------------------------------------------

namespace {

bool valid_joint(const std::optional<Rig>& rig, int joint) { return rig && joint >= 0 && joint < int(rig->skeleton.joints.size()); }

}  // namespace

bool Document::smooth_joint_weights(int joint, int iterations, float strength) {
    if (!can_paint() || !valid_joint(rig_, joint)) return false;
    end_stroke();
    const SkinWeights before = *weights_;
    rs::smooth_joint_weights(*weights_, *paint_surface(), joint, iterations, strength, paint_.locks);
    weights_edited(before, "Smoothed the weights of " + rig_->skeleton.joints[size_t(joint)].name);
    return true;
}

bool Document::prune_weights(float threshold) {
    if (!can_paint()) return false;
    end_stroke();
    const SkinWeights before = *weights_;
    prune_weights_below(*weights_, threshold, paint_.locks);
    char what[64];
    std::snprintf(what, sizeof what, "Pruned weights below %g", double(threshold));
    weights_edited(before, what);
    return true;
}

bool Document::mirror_weights(bool left_to_right) {
    if (!can_paint()) return false;
    end_stroke();
    const SkinWeights before = *weights_;
    size_t unmatched = 0;
    mirror_weights_side(*weights_, *paint_surface(), paint_.bone_mirror, left_to_right, paint_.locks, &unmatched);
    weights_edited(before, left_to_right ? "Mirrored the weights left to right" : "Mirrored the weights right to left");
    if (unmatched) log(std::to_string(unmatched) + " vertices have no mirror image within 1e-4 of the size: kept theirs");
    return true;
}

bool Document::reset_weights() {
    if (!can_paint() || !paint_.automatic) return false;
    end_stroke();
    const SkinWeights before = *weights_;
    *weights_ = *paint_.automatic;
    weights_edited(before, "Reset the weights to the automatic ones");
    return true;
}

bool Document::reheat_joint(int joint, float blend) {
    if (!can_paint() || !paint_.automatic || !valid_joint(rig_, joint)) return false;
    end_stroke();
    // The joints around it: itself, its parent and its children (the flesh they share).
    std::vector<int> group{joint};
    const auto& joints = rig_->skeleton.joints;
    if (joints[size_t(joint)].parent >= 0) group.push_back(joints[size_t(joint)].parent);
    for (size_t k = 0; k < joints.size(); ++k)
        if (joints[k].parent == joint) group.push_back(int(k));
    const SkinWeights before = *weights_;
    blend_automatic_weights(*weights_, *paint_.automatic, group, blend, paint_.locks);
    weights_edited(before, "Re-heated " + joints[size_t(joint)].name + " and the " + std::to_string(group.size() - 1) +
                               " joint(s) around it");
    return true;
}

}  // namespace rs
