// What the app and the command line work on: a project and its loaded mesh.
#pragma once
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
};

struct OpenOptions {
    std::optional<std::string> template_name;  // default: guessed from the mesh's proportions
    std::optional<Axes> axes;                  // default: +Z front, +Y up (or the project's)
    std::string widgets_file;                  // positions from a widgets JSON file
};

// Opens a mesh (placing a template over it) or a .rig.json project (its mesh and widgets).
Scene open_scene(const std::string& path, const OpenOptions& options = {});

// "quadruped" when the mesh is longer (front to back) than 0.9 of its height, else "biped".
std::string guess_template(const Bounds& bounds);

std::string bundled_sample(const std::string& name);  // assets/samples/NAME.glb

}  // namespace rs
