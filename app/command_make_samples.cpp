#include "app/command_make_samples.h"

#include "app/command_common.h"

#include "core/export/gltf_save.h"
#include "core/sample/sample_characters.h"

#include <cstdio>
#include <exception>
#include <filesystem>

namespace rs {
namespace {

void write_sample(const Mesh& mesh, const std::filesystem::path& path) {
    save_glb(mesh, path.string());
    std::printf("%s: %zu vertices, %zu triangles\n", path.string().c_str(), mesh.vertex_count(), mesh.triangle_count());
}

}  // namespace

int run_make_samples(const std::string& out_dir) {
    try {
        const std::filesystem::path dir(out_dir);
        std::filesystem::create_directories(dir);
        write_sample(make_sample_biped(), dir / "biped.glb");
        write_sample(make_sample_quadruped(), dir / "quadruped.glb");
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rigstudio make-samples: %s\n", e.what());
        return 1;
    }
}

int command_make_samples_cli(const std::vector<std::string>& argv) {
    const Args args = parse_args(argv, {"--out"}, {});
    if (!args.positional.empty()) throw UsageError("make-samples takes no FILE");
    if (!args.has("--out")) throw UsageError("make-samples needs --out DIR");
    return run_make_samples(args.get("--out"));
}

}  // namespace rs
