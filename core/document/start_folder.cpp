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
    std::string dir = base.empty() ? std::string() : fs::path(base).parent_path().string();
    if (dir.empty() && !base.empty()) dir = ".";
    return folder_writable(dir) ? dir : home_folder();
}

}  // namespace rs
