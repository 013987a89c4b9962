// What an export carries to an engine and what stays in RigStudio, and the flags for anything
// an engine would mishandle. Made before writing (the app shows it next to the Export button)
// and printed by `rigstudio export`.
#pragma once
#include "core/base/json_util.h"

#include <cstddef>
#include <string>
#include <vector>

namespace rs {

struct ExportReport {
    std::string path;  // the file written (or to be written)
    // What travels.
    size_t vertices = 0, triangles = 0, primitives = 0, materials = 0, textures = 0;
    size_t joints = 0;           // deform joints
    int influences = 4;          // slots per vertex: 4 (JOINTS_0) or 8 (JOINTS_0 and JOINTS_1)
    bool rest_pose = false;      // the nodes carry the rest pose (else the current pose)
    std::vector<std::string> clips;  // library poses written as one-key animations
    std::vector<std::string> animations;  // animation clips baked at their fps, by name
    // What stays in RigStudio (it rebuilds them from the project in the file's extras).
    size_t controls = 0, attributes = 0, solvers = 0, constraints = 0, driven_curves = 0;
    size_t library_poses = 0;    // saved poses (in the extras; clips only with poses as animations)
    size_t widgets = 0;
    bool project_in_file = true;  // the project rides in the file (glTF's extras; FBX has no place for it)
    // Problems an engine would mishandle, each with what was done about it.
    std::vector<std::string> flags;
    size_t bytes = 0;            // file size, once written
};

// The report as lines for a terminal or a panel: "travels: ...", "stays in RigStudio: ...",
// then one "flag: ..." line per flag (or "flags: none").
std::vector<std::string> export_report_lines(const ExportReport& report);

json export_report_json(const ExportReport& report);

}  // namespace rs
