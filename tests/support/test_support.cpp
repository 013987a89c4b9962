#include "support/test_support.h"

#include "core/io/mesh_load.h"
#include "core/project/scene.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rs::test {

std::string shared_asset(const std::string& name) {
    const fs::path p = fs::path(RIGSTUDIO_SHARED_ASSETS) / name;
    return fs::exists(p) ? p.string() : std::string();
}

std::vector<SharedCharacter> shared_characters() {
    std::vector<SharedCharacter> out;
    const fs::path dir(RIGSTUDIO_SHARED_ASSETS);
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".glb" && ext != ".obj")) continue;
        SharedCharacter c{e.path().filename().string(), e.path().string()};
        if (c.name == "spot.obj") c.front = "-Z";  // ../shared/assets/README.md: "faces -Z"
        out.push_back(c);
    }
    std::sort(out.begin(), out.end(), [](const SharedCharacter& a, const SharedCharacter& b) { return a.name < b.name; });
    return out;
}

Scene open_character(const SharedCharacter& character) {
    OpenOptions options;
    options.axes = Axes{character.front, "+Y"};
    return open_scene(character.path, options);
}

Mesh character_mesh(const SharedCharacter& character) { return load_mesh(character.path, Axes{character.front, "+Y"}); }

namespace {
struct TempRoot {
    fs::path path;
    TempRoot() {
        char tmpl[] = "/tmp/rigstudio-test-XXXXXX";
        path = mkdtemp(tmpl);
    }
    ~TempRoot() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};
}  // namespace

std::string temp_dir() {
    static TempRoot root;
    static int counter = 0;
    fs::path dir = root.path / std::to_string(counter++);
    fs::create_directories(dir);
    return dir.string();
}

std::string sample_copy(const std::string& name, const std::string& path) {
    fs::copy_file(bundled_sample(name), path);
    return path;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string moved_obj(const std::string& path, const std::function<glm::vec3(glm::vec3)>& move, const std::string& suffix) {
    const std::string out = temp_dir() + "/" + fs::path(path).stem().string() + "_" + suffix + ".obj";
    std::istringstream in(read_file(path));
    std::string text, line;
    while (std::getline(in, line)) {
        glm::vec3 p;
        const bool vertex = line.rfind("v ", 0) == 0, normal = line.rfind("vn ", 0) == 0;
        if ((vertex || normal) && std::sscanf(line.c_str() + (vertex ? 2 : 3), "%f %f %f", &p.x, &p.y, &p.z) == 3) {
            const glm::vec3 q = vertex ? move(p) : move(p) - move(glm::vec3(0.0f));  // normals: the linear part
            char v[96];
            std::snprintf(v, sizeof v, "%s %.9g %.9g %.9g", vertex ? "v" : "vn", double(q.x), double(q.y), double(q.z));
            line = v;
        }
        text += line + "\n";
    }
    write_file(out, text);
    return out;
}

std::string shifted_obj(const std::string& path, float dx) {
    return moved_obj(path, [dx](glm::vec3 p) { return p + glm::vec3(dx, 0.0f, 0.0f); }, "shifted");
}

std::string write_obj(const Mesh& mesh, const std::string& path) {
    std::ofstream out(path);
    char line[120];
    for (const glm::vec3& p : mesh.positions) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(p.x), double(p.y), double(p.z));
        out << line;
    }
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3)
        out << "f " << mesh.indices[f] + 1 << ' ' << mesh.indices[f + 1] + 1 << ' ' << mesh.indices[f + 2] + 1 << '\n';
    return path;
}

float worst_widget_gap(const Project& p, const Project& q) {
    float worst = p.widgets.widgets.size() == q.widgets.widgets.size() ? 0.0f : 1e9f;
    for (size_t w = 0; w < std::min(p.widgets.widgets.size(), q.widgets.widgets.size()); ++w)
        worst = std::max(worst, glm::length(p.widgets.widgets[w].position - q.widgets.widgets[w].position));
    return worst;
}

void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

RunResult run_rigstudio(const std::string& args) {
    const std::string dir = temp_dir();
    const std::string out = dir + "/stdout", err = dir + "/stderr";
    const std::string cmd = std::string("'") + RIGSTUDIO_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

std::string bundled_asset(const std::string& relative) {
    return (fs::path(RIGSTUDIO_ASSET_DIR) / relative).string();
}

}  // namespace rs::test

// Assimp 5.2 leaks parts of its FBX parse tree when it refuses a malformed FBX (a truncated ASCII
// file is enough), and the zlib streams of arrays it fails to inflate (RigStudio calls no zlib):
// its leaks, not RigStudio's, are kept out of the sanitizer build's leak check.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\nleak:libz.so\n"; }
