// What the app and the command line work on: a project and its loaded mesh.
#pragma once
#include "core/fit/fit_report.h"
#include "core/mesh/mesh.h"
#include "core/project/project.h"

#include <optional>
#include <string>

namespace rs {

struct Scene {
    Project project;
    Mesh mesh;
    Bounds bounds;
    std::string project_path;  // "" until saved or when opened from a mesh
    FitReport fit;             // how the widgets were fitted when a mesh was opened (notes say when skipped)
};

struct OpenOptions {
    std::optional<std::string> template_name;  // default: chosen from the mesh's shape (choose_template)
    std::optional<Axes> axes;                  // default: +Z front, +Y up (or the project's)
    std::string widgets_file;                  // positions from a widgets JSON file
    // Fit the template to the mesh's geometry (core/fit/auto_fit.h). false: the bounds
    // placement only, with the template guessed from the bounds' proportions (the behaviour
    // before the fit existed, `--no-fit` on the command line).
    bool fit = true;
};

// Opens a mesh (placing a template over it and fitting it) or a .rig.json project (its mesh and widgets).
Scene open_scene(const std::string& path, const OpenOptions& options = {});

// The scene with its character turned by quarter turns about up (each 90 degrees
// counter-clockwise seen from above: to the character's left) on top of the project's turn:
// the mesh turned (as read, before its move onto x = 0) and its mirror plane found again, and
// the project's template placed and fitted again (the widgets' old positions were for the
// other facing). The pose, poses, clips and painted weights stay. Throws InputError when the
// template cannot be read.
Scene turn_scene(const Scene& scene, int quarter_turns);

// The scene read with other axes, for a mesh from a file with no up axis of its own (OBJ, PLY,
// OFF, STL) whose up was read wrongly (core/fit/upright.h): the mesh taken back to the file's
// frame and read with `axes` (exactly: the axes' rotations are signed permutations), turned to
// face +Z as its shape says (core/fit/facing.h), its mirror plane found again, and a template
// chosen, placed and fitted again. The pose, poses, clips and painted weights stay. Throws
// InputError when the axes are not valid or the template cannot be read.
Scene reread_scene(const Scene& scene, const Axes& axes);

// "quadruped" when the mesh is longer (front to back) than 0.9 of its height, else "biped".
std::string guess_template(const Bounds& bounds);

std::string bundled_sample(const std::string& name);  // assets/samples/NAME.glb

}  // namespace rs
