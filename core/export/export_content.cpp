#include "core/export/export_content.h"

#include "core/base/input_error.h"
#include "core/pose/named_pose.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_skinning.h"

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

constexpr double kScaleTolerance = 1e-4;  // relative scale or shear we call "no scale"

bool ends_with(const std::string& s, const std::string& end) {
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

std::vector<glm::mat4> posed_world(const Rig& rig, const RigPose& pose) {
    RigState state;
    state.resize(rig);
    evaluate(rig, pose, state);
    std::vector<glm::mat4> world(rig.skeleton.joints.size());
    joint_worlds(rig, state, world);
    return world;
}

std::vector<glm::mat4> rest_world(const Skeleton& skeleton) {
    std::vector<glm::mat4> world;
    for (const Joint& j : skeleton.joints) world.push_back(j.rest);
    return world;
}

void check_inputs(const ExportInput& in, const ExportOptions& options, const std::string& path) {
    const Mesh& mesh = in.mesh;
    const Rig& rig = in.rig;
    const RigPose& pose = in.pose;
    const SkinWeights& weights = in.weights;
    if (!is_export_path(path)) throw InputError(path, "an export is written as .glb, .gltf or .fbx");
    if (options.influences != 4 && options.influences != 8) throw InputError(path, "influences must be 4 or 8");
    if (weights.vertex_count() != mesh.vertex_count())
        throw InputError(path, "the skin weights are for " + std::to_string(weights.vertex_count()) + " vertices, the mesh has " +
                                   std::to_string(mesh.vertex_count()));
    if (pose.channels.size() != rig.controls.size() || pose.attributes.size() != rig.attributes.size())
        throw InputError(path, "the pose was made for another rig");
}

void count_what_stays(const ExportInput& in, ExportReport& r) {
    const Rig& rig = in.rig;
    r.controls = rig.controls.size();
    r.attributes = rig.attributes.size();
    for (const RigStep& step : rig.steps) {
        if (const auto* custom = std::get_if<CustomStep>(&step)) {  // counted by the label it carries
            ++(custom->report == StepReport::Solver ? r.solvers : custom->report == StepReport::DrivenCurve ? r.driven_curves : r.constraints);
            continue;
        }
        if (std::holds_alternative<TwoBoneIkStep>(step) || std::holds_alternative<SplineIkStep>(step)) ++r.solvers;
        else if (std::holds_alternative<DrivenStep>(step)) ++r.driven_curves;
        else if (!std::holds_alternative<FkStep>(step)) ++r.constraints;  // follow, blend, twist, space
    }
    r.library_poses = in.library.size();
    r.widgets = in.widgets;
}

void flag_scale(const LocalPose& pose, const std::string& what, std::vector<std::string>& flags) {
    if (pose.max_scale_error <= kScaleTolerance) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g%%", 100.0 * pose.max_scale_error);
    flags.push_back(what + ": joint " + pose.worst_joint + " carries scale or shear (up to " + buf +
                    "), which engines mishandle; only its translation and rotation were written");
}

void flag_weights(const ExportContent& c, const ExportOptions& options, std::vector<std::string>& flags) {
    const ExportWeights& w = c.weights;
    if (w.pruned_vertices)
        flags.push_back(std::to_string(w.pruned_vertices) + " vertices had more than " + std::to_string(options.influences) +
                        " influences: the smallest were dropped and the rest renormalised" +
                        (options.influences == 4 ? " (choose 8 influences to keep them)" : ""));
    if (w.unweighted_vertices)
        flags.push_back(std::to_string(w.unweighted_vertices) + " vertices had no weight: bound fully to the root joint " +
                        c.skeleton.names[0]);
    if (w.moved_vertices)
        flags.push_back(std::to_string(w.moved_vertices) + " vertices had weight on joints that are not exported: moved to their deform parents");
    if (options.influences == 8) {
        size_t beyond_four = 0;
        for (size_t v = 0; v < w.weights.vertex_count(); ++v) beyond_four += w.weights.weights[v * 8 + 4] > 0.0f;
        if (beyond_four)
            flags.push_back(std::to_string(beyond_four) + " vertices use more than 4 influences (JOINTS_1/WEIGHTS_1): three.js and "
                            "some engines read only the first 4 (in Unity set Skin Weights to Unlimited)");
    }
    if (c.skeleton.joints.size() > 256)
        flags.push_back(std::to_string(c.skeleton.joints.size()) + " joints: more than 256, beyond what some engines skin in one mesh");
}

// The baked clips' names in the report, and a flag for a clip whose joints carry scale or shear.
void report_baked_clips(const std::vector<BakedClip>& clips, ExportReport& report) {
    for (const BakedClip& clip : clips) {
        report.animations.push_back(clip.name);
        double worst = 0.0;
        std::string joint;
        for (const LocalPose& f : clip.frames)
            if (f.max_scale_error > worst) worst = f.max_scale_error, joint = f.worst_joint;
        if (worst <= 1e-4) continue;  // as the pose's "no scale"
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g%%", 100.0 * worst);
        report.flags.push_back("clip '" + clip.name + "': joint " + joint + " carries scale or shear (up to " + buf +
                               "), which engines mishandle; only its translation and rotation were written");
    }
}

}  // namespace

ExportContent prepare_export(const ExportInput& in, const ExportOptions& options, const std::string& path) {
    check_inputs(in, options, path);
    const Rig& rig = in.rig;
    const RigPose& pose = in.pose;
    ExportContent c;
    try {
        c.skeleton = export_skeleton(rig.skeleton);
    } catch (const std::invalid_argument& e) {
        throw InputError(path, e.what());
    }
    c.nodes = local_pose(c.skeleton, options.rest ? rest_world(rig.skeleton) : posed_world(rig, pose));
    c.inverse_binds = export_inverse_binds(c.skeleton, rig.skeleton);
    c.weights = export_weights(in.weights, c.skeleton, options.influences);
    c.project = in.extras;

    ExportReport& r = c.report;
    if (options.poses_as_animations) {
        for (const LibraryPose& saved : in.library) {
            try {
                BakedClip clip{saved.name, 30, {local_pose(c.skeleton, posed_world(rig, resolve_pose(rig, saved.pose, path)))}, {}, {}};
                flag_scale(clip.frames[0], "pose '" + saved.name + "'", r.flags);
                c.clips.push_back(std::move(clip));
                r.clips.push_back(saved.name);
            } catch (const InputError& e) {
                r.flags.push_back("saved pose '" + saved.name + "' does not fit this rig and was left out (" + e.what() + ")");
            }
        }
    }
    report_baked_clips(in.baked, r);
    r.path = path;
    const Mesh& mesh = in.mesh;
    r.vertices = mesh.vertex_count();
    r.triangles = mesh.triangle_count();
    r.primitives = std::max<size_t>(1, mesh.primitives.size());
    r.materials = mesh.materials.size();
    r.textures = mesh.textures.size();
    r.joints = c.skeleton.joints.size();
    r.influences = options.influences;
    r.rest_pose = options.rest;
    count_what_stays(in, r);
    flag_scale(c.nodes, options.rest ? "the rest pose" : "the current pose", r.flags);
    flag_weights(c, options, r.flags);
    return c;
}

bool is_export_path(const std::string& path) { return ends_with(path, ".glb") || ends_with(path, ".gltf") || is_fbx_path(path); }

bool is_fbx_path(const std::string& path) { return ends_with(path, ".fbx"); }

}  // namespace rs
