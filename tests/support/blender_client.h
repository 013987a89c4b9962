// Runs Blender's own FBX importer on exported files (tools/blender/fbx_check.py, headless:
// `blender -b --factory-startup`) and returns what Blender made of each: armatures, bones,
// vertex groups per vertex, the skinned mesh's evaluated world positions (brought back from
// Blender's Z-up frame to the file's Y-up one), materials, images and takes, each played frame
// by frame. A missing Blender is a failure, not a skip: scripts/setup.sh installs it.
#pragma once
#include "support/test_support.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <map>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace rs::test {

// One take as Blender's timeline plays it.
struct BlenderTake {
    int first = 0, last = 0;  // the first and last keyed frame
    double fps = 0.0;         // the scene's frame rate after the import
    std::vector<std::vector<glm::vec3>> frames;  // positions per whole frame, first to last
};

struct BlenderImport {
    int armatures = 0, meshes = 0, skinned_meshes = 0, images = 0;
    std::vector<std::string> bones;
    std::vector<int> groups;           // per vertex: vertex groups weighing it above 0
    std::vector<glm::vec3> positions;  // per vertex (Blender keeps FBX's control point order)
    std::vector<std::string> material_names;
    std::vector<glm::vec4> material_colors;
    std::vector<bool> material_textured;  // an image embedded in the file feeds its base colour
    std::map<std::string, std::vector<glm::vec3>> clips;  // per take: positions at its first key
    std::map<std::string, BlenderTake> takes;
};

struct BlenderResult {
    bool ran = false;
    std::string problem;
    std::vector<BlenderImport> files;  // per input, in order
};

namespace detail {

// Blender's FBX importer turns the file's Y up into its Z up: (x, y, z) -> (x, -z, y).
inline std::vector<glm::vec3> from_blender(const nlohmann::json& flat) {
    std::vector<glm::vec3> out;
    for (size_t i = 0; i + 2 < flat.size(); i += 3) out.emplace_back(flat[i].get<float>(), flat[i + 2].get<float>(), -flat[i + 1].get<float>());
    return out;
}

// Runs tools/blender/SCRIPT headless with `args` (each quoted), its output to DIR/out. Returns
// the problem, or "" when Blender exited with 0.
inline std::string run_blender(const std::string& script, const std::vector<std::string>& args, const std::string& dir) {
    std::string cmd = "blender -b --factory-startup --python-exit-code 1 --python '" + bundled_asset("../tools/blender/" + script) + "' --";
    for (const std::string& a : args) cmd += " '" + a + "'";
    cmd += " >'" + dir + "/out' 2>&1 </dev/null";
    const int status = std::system(cmd.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 0) return "";
    return code == 127 ? "blender is not installed (scripts/setup.sh installs it)"
                       : "blender exited with " + std::to_string(code) + ": " + read_file(dir + "/out");
}

}  // namespace detail

// One Blender run over every file (starting Blender is most of the time).
inline BlenderResult import_with_blender(const std::vector<std::string>& fbx_files) {
    BlenderResult r;
    const std::string dir = temp_dir();
    std::vector<std::string> args;
    for (size_t i = 0; i < fbx_files.size(); ++i) args.insert(args.end(), {fbx_files[i], dir + "/" + std::to_string(i) + ".json"});
    r.problem = detail::run_blender("fbx_check.py", args, dir);
    if (!r.problem.empty()) return r;
    for (size_t i = 0; i < fbx_files.size(); ++i) {
        const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/" + std::to_string(i) + ".json"), nullptr, false);
        if (!j.is_object()) {
            r.problem = "fbx_check.py wrote no result for " + fbx_files[i];
            return r;
        }
        BlenderImport b;
        b.armatures = j.value("armatures", 0);
        b.meshes = j.value("meshes", 0);
        b.skinned_meshes = j.value("skinned_meshes", 0);
        b.images = j.value("images", 0);
        b.bones = j.value("bones", std::vector<std::string>());
        b.groups = j.value("groups", std::vector<int>());
        if (j.contains("positions")) b.positions = detail::from_blender(j["positions"]);
        for (const auto& m : j.value("materials", nlohmann::json::array())) {
            b.material_names.push_back(m.value("name", ""));
            const auto c = m.value("color", std::vector<float>{0, 0, 0, 0});
            b.material_colors.emplace_back(c[0], c[1], c[2], c[3]);
            b.material_textured.push_back(m.value("textured", false));
        }
        if (j.contains("clips"))
            for (const auto& [name, positions] : j["clips"].items()) b.clips[name] = detail::from_blender(positions);
        if (j.contains("takes"))
            for (const auto& [name, t] : j["takes"].items()) {
                BlenderTake& take = b.takes[name];
                take.first = t.value("first", 0);
                take.last = t.value("last", 0);
                take.fps = t.value("fps", 0.0);
                for (const auto& positions : t.value("frames", nlohmann::json::array())) take.frames.push_back(detail::from_blender(positions));
            }
        r.files.push_back(std::move(b));
    }
    r.ran = true;
    return r;
}

}  // namespace rs::test
