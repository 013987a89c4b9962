// A RigStudio project: the inputs of a rig (mesh path, axes, template, every widget, options).
// The rig itself is rebuilt from these; nothing derived is stored. The current pose and
// the pose library and the animation clips are kept by control name, and painted weights by
// joint name. Saved as .rig.json.
#pragma once
#include "core/anim/clip.h"
#include "core/mesh/axes.h"
#include "core/mesh/mesh.h"
#include "core/pose/named_pose.h"
#include "core/project/painted_weights.h"
#include "core/widgets/widget_set.h"

#include <optional>
#include <string>

namespace rs {

struct ProjectOptions {
    bool xray = true;  // see-through mesh so widgets inside the body stay visible
};

struct Project {
    std::string mesh_path;      // absolute (or as given); stored relative to the project file
    Axes axes;
    // The x of the character's mirror plane once the file is turned to RigStudio's axes
    // (core/geom/mirror_plane.h): the mesh is moved by -mirror_x on opening, so the plane is
    // x = 0 in RigStudio's frame.
    float mirror_x = 0.0f;
    // Quarter turns about up (0..3, each 90 degrees counter-clockwise seen from above) once the
    // file is in RigStudio's axes, that make the character face +Z (core/fit/facing.h): the
    // mesh is turned on opening, before the mirror plane is found.
    int turn = 0;
    // Degrees about up, in (-45, 45], once the file is in RigStudio's axes and before the
    // quarter turns, that put a character modelled turned off the axes square: its mirror plane
    // across X or Z (core/geom/mirror_yaw.h).
    float yaw = 0.0f;
    std::string template_name;  // "biped", "quadruped", ...
    WidgetSet widgets;          // includes added parts; mirror options live here
    ProjectOptions options;
    NamedPose pose;                    // the current pose of the rig (empty: rest)
    std::vector<LibraryPose> library;  // the pose library
    std::optional<PaintedWeights> painted;  // weights painted by hand (none: the automatic ones)
    std::vector<Clip> clips;                // animation clips, keyed by control name (names unique)
};

// The JSON text of a project saved at `project_path` (the mesh path is made relative to it).
std::string project_to_json(const Project& project, const std::string& project_path);
Project project_from_json(const std::string& text, const std::string& project_path);

void save_project(const Project& project, const std::string& path);  // atomic
Project load_project(const std::string& path);                       // InputError on bad input

bool is_project_path(const std::string& path);  // ends with .rig.json

}  // namespace rs
