#include "core/document/start_folder.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rs {

bool folder_writable(const std::string& dir) {
    std::error_code ec;
    return !dir.empty() && fs::is_directory(dir, ec) && ::access(dir.c_str(), W_OK | X_OK) == 0;
}

std::string home_folder() {
    const char* home = std::getenv("HOME");
    return home && *home ? std::string(home) : fs::current_path().string();
}

std::string start_folder(const Scene& scene) {
    const std::string& base = scene.project_path.empty() ? scene.project.mesh_path : scene.project_path;
    if (base.empty()) return home_folder();
    const fs::path parent = fs::path(base).parent_path();  // "" for a bare file name: the working folder
    const std::string dir = (parent.empty() ? fs::path(".") : parent).string();
    return folder_writable(dir) ? dir : home_folder();
}

}  // namespace rs
