// Helpers shared by the test programs: where the shared third-party assets are, temporary
// directories, running the rigstudio binary.
#pragma once
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <functional>
#include <string>
#include <vector>

namespace rs {
struct Mesh;
struct Project;
struct Scene;
}

namespace rs::test {

// ../shared/assets/NAME, or "" when ../shared is absent (a user's fresh clone).
std::string shared_asset(const std::string& name);

// Skips the current test with a clear message when ../shared/assets is absent.
#define RS_REQUIRE_SHARED_ASSET(var, name)                                                      \
    const std::string var = ::rs::test::shared_asset(name);                                     \
    if (var.empty()) GTEST_SKIP() << "../shared/assets/" << name << " is absent (fresh clone): skipped"

// Every character mesh in ../shared/assets (.glb and .obj at its top level), sorted, with the
// front axis its README gives (spot.obj faces -Z; the others +Z). Empty when ../shared is absent.
struct SharedCharacter {
    std::string name;  // file name, e.g. "Fox.glb"
    std::string path;
    std::string front = "+Z";
};
std::vector<SharedCharacter> shared_characters();
// The character opened as the app opens it (fitted), facing its front axis with +Y up.
Scene open_character(const SharedCharacter& character);
// The character's mesh only, read facing its front axis with +Y up (not turned, not centred).
Mesh character_mesh(const SharedCharacter& character);

std::string temp_dir();  // a fresh directory under /tmp, removed at exit
// The bundled sample NAME (assets/samples/NAME.glb) copied to `path`, which it returns: a test
// works on its own copy, and what the app writes beside it goes into the test's directory.
std::string sample_copy(const std::string& name, const std::string& path);
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& bytes);
// The OBJ at `path` with every vertex (and vertex normal) mapped by `move`, in a temporary
// file named STEM_SUFFIX.obj.
std::string moved_obj(const std::string& path, const std::function<glm::vec3(glm::vec3)>& move, const std::string& suffix);
// The OBJ at `path` with every vertex moved by dx along the file's X, in a temporary file.
std::string shifted_obj(const std::string& path, float dx);
// Writes the mesh's positions and triangles (no normals, no materials) as an OBJ: a character
// from another format as a file with no axes of its own. Returns `path`.
std::string write_obj(const Mesh& mesh, const std::string& path);
// The furthest any widget of `p` is from the same widget of `q` (1e9 when their counts differ).
float worst_widget_gap(const Project& p, const Project& q);

struct RunResult {
    int exit_code = -1;
    std::string out, err;
};
// Runs the rigstudio binary with arguments (already shell-quoted where needed).
RunResult run_rigstudio(const std::string& args);
std::string bundled_asset(const std::string& relative);  // assets/RELATIVE in the source tree

}  // namespace rs::test
