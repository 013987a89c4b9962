#include "core/export/export_report.h"

namespace rs {

namespace {

std::string count(size_t n, const std::string& one, const std::string& many = "") {
    return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

}  // namespace

std::vector<std::string> export_report_lines(const ExportReport& r) {
    std::vector<std::string> lines;
    std::string travels = "travels: the mesh (" + count(r.vertices, "vertex", "vertices") + ", " + count(r.triangles, "triangle") + ", " +
                          count(r.materials, "material") + ", " + count(r.textures, "texture") + "), " +
                          count(r.joints, "deform joint") + " under one root, " + std::to_string(r.influences) +
                          " influences per vertex, the " + (r.rest_pose ? "rest" : "current") + " pose on the joints";
    if (!r.clips.empty()) travels += ", " + count(r.clips.size(), "pose") + " as one-key animations";
    if (!r.animations.empty()) travels += ", " + count(r.animations.size(), "clip") + " baked as animations";
    lines.push_back(travels);
    lines.push_back("stays in RigStudio: " + count(r.controls, "control") + ", " + count(r.solvers, "IK solver") + ", " +
                    count(r.constraints, "constraint") + ", " + count(r.driven_curves, "driven curve") + " of " +
                    count(r.attributes, "attribute") + " (the widgets, template and " + count(r.library_poses, "saved pose") +
                    (r.project_in_file ? " ride in the file's extras, so RigStudio can reopen it and rebuild the rig)"
                                       : " stay in the project: FBX has no place for them, so reopening the FBX gives the template)"));
    if (r.flags.empty()) lines.push_back("flags: none");
    for (const std::string& f : r.flags) lines.push_back("flag: " + f);
    return lines;
}

json export_report_json(const ExportReport& r) {
    return {
        {"path", r.path},
        {"travels", {{"vertices", r.vertices}, {"triangles", r.triangles}, {"primitives", r.primitives},
                     {"materials", r.materials}, {"textures", r.textures}, {"joints", r.joints},
                     {"influences", r.influences}, {"pose", r.rest_pose ? "rest" : "current"}, {"clips", r.clips}, {"animations", r.animations}}},
        {"stays", {{"controls", r.controls}, {"attributes", r.attributes}, {"solvers", r.solvers},
                   {"constraints", r.constraints}, {"driven_curves", r.driven_curves},
                   {"library_poses", r.library_poses}, {"widgets", r.widgets}}},
        {"flags", r.flags},
        {"bytes", r.bytes},
    };
}

}  // namespace rs
