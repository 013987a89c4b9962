// Where Save As and Export start (issue #17, item 6): the project's folder, or the mesh's for a
// project not saved yet, when the user can write there; else the home folder (a mesh opened
// from a read-only or somebody else's folder).
#pragma once
#include "core/project/scene.h"

#include <string>

namespace rs {

bool folder_writable(const std::string& dir);  // an existing directory the process may create files in
std::string home_folder();                     // $HOME, or the current directory without one
std::string start_folder(const Scene& scene);

}  // namespace rs
