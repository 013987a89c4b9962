#include "core/document/pose_commands.h"

#include "core/pose/pose_file.h"
#include "core/pose/pose_transfer.h"
#include "core/project/project.h"
#include "core/project/scene_rig.h"
#include "core/rig/ikfk_match.h"

#include <algorithm>
#include <filesystem>

namespace rs {

const RigModule* limb_of_control(const Rig& rig, int control) {
    if (control < 0 || control >= int(rig.controls.size())) return nullptr;
    const RigControl& c = rig.controls[control];
    for (const RigModule& m : rig.modules)
        if (m.name == c.module && m.has_ik()) return &m;
    // A control of a part carried by a limb's end (a hand on a wrist) switches that limb: walk up
    // from the part's first joint to the first joint of an IK module.
    const int first = [&] {
        for (size_t j = 0; j < rig.skeleton.joints.size(); ++j)
            if (rig.skeleton.joints[j].module == c.module) return int(j);
        return -1;
    }();
    for (int j = first >= 0 ? rig.skeleton.joints[first].parent : -1; j >= 0; j = rig.skeleton.joints[j].parent)
        for (const RigModule& m : rig.modules)
            if (m.has_ik() && m.name == rig.skeleton.joints[j].module) return &m;
    return nullptr;
}

RigPose switched_ikfk(const Rig& rig, const RigPose& pose, const RigModule& limb, bool* to_fk) {
    const int module = int(&limb - rig.modules.data());
    const bool fk = pose.attributes[limb.limb.ikfk] > 50.0f;
    RigPose next = pose;
    RigState scratch;
    scratch.resize(rig);
    if (fk) switch_to_fk(rig, next, scratch, module);
    else switch_to_ik(rig, next, scratch, module);
    if (to_fk) *to_fk = fk;
    return next;
}

RigPose with_controls_from(const Rig& rig, const RigPose& pose, const RigPose& other, const std::vector<int>& controls) {
    RigPose next = pose;
    for (int c : controls) {
        next.channels[c] = other.channels[c];
        for (int a : rig.controls[c].attributes) next.attributes[a] = other.attributes[a];
    }
    return next;
}

std::string unique_pose_name(const std::vector<LibraryPose>& library, const std::string& name) {
    const std::string base = name.empty() ? "pose" : name;
    std::string unique = base;
    for (int n = 2; std::any_of(library.begin(), library.end(), [&](const LibraryPose& p) { return p.name == unique; }); ++n)
        unique = base + " " + std::to_string(n);
    return unique;
}

std::vector<LibraryPose> read_library_poses(const Rig& rig, const std::string& path, std::string* message) {
    std::vector<LibraryPose> incoming;
    if (!is_project_path(path)) {
        const RigPose p = load_pose(rig, path);
        incoming.push_back({std::filesystem::path(path).stem().string(), capture_pose(rig, p), ""});
        if (message) *message = "Imported pose " + path;
        return incoming;
    }
    // Another character: its current pose and library, transferred.
    const Scene other = open_scene(path);
    const Rig from = build_scene_rig(other).result.rig;
    TransferReport r;
    incoming = other.project.library;
    if (!other.project.pose.controls.empty()) incoming.insert(incoming.begin(), {"current", other.project.pose, ""});
    for (LibraryPose& p : incoming) {
        p.pose = transfer_pose(p.pose, from, rig, &r);
        p.thumbnail_png.clear();  // it showed the other character
        p.name += " (" + std::filesystem::path(path).stem().stem().string() + ")";
    }
    if (message)
        *message = "Transferred " + std::to_string(incoming.size()) + " pose(s) from " + path + " (translations x" +
                   std::to_string(r.scale).substr(0, 5) + ")";
    return incoming;
}

}  // namespace rs
