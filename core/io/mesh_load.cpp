#include "core/io/mesh_load.h"
#include "core/io/assimp_load.h"
#include "core/io/gltf_load.h"
#include "core/io/obj_load.h"
#include "core/io/off_load.h"
#include "core/io/ply_load.h"
#include "core/io/stl_load.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace rs {

namespace {

std::string lower_extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// Larger than any character mesh; refused before reading, so a file cannot exhaust memory.
constexpr uintmax_t kMaxMeshFileBytes = uintmax_t(1) << 30;

bool default_axes(const Axes& axes) { return axes.front == "+Z" && axes.up == "+Y"; }

Mesh read_by_extension(const std::string& path, const std::string& ext, const Axes& axes) {
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path, "cannot read the file (" + ec.message() + ")");
    if (size > kMaxMeshFileBytes) throw InputError(path, "the file is larger than 1 GiB");
    if (ext == ".gltf" || ext == ".glb") return read_gltf(path);
    if (size == 0) throw InputError(path, "the file is empty");
    // --front or --up replace the axes the file declares (FBX, Collada); by default they decide.
    if (is_assimp_extension(ext)) return read_assimp(path, default_axes(axes));
    const std::string bytes = read_text_file(path);
    if (bytes.empty()) throw InputError(path, "the file is empty");
    if (ext == ".obj") return read_obj(bytes, path);
    if (ext == ".ply") return read_ply(bytes, path);
    if (ext == ".off") return read_off(bytes, path);
    return read_stl(bytes, path);
}

void apply_rotation(Mesh& mesh, const glm::mat3& r) {
    for (glm::vec3& p : mesh.positions) p = r * p;
    for (glm::vec3& n : mesh.normals) n = r * n;  // a rotation: normals transform alike
}

}  // namespace

bool is_mesh_extension(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".gltf" || ext == ".glb" || ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl" ||
           is_assimp_extension(ext);
}

bool lacks_up_axis(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}

void validate_mesh(const Mesh& mesh, const std::string& path) {
    if (mesh.positions.empty()) throw InputError(path, "the file has no vertices");
    if (mesh.indices.size() < 3) throw InputError(path, "the file has no triangles");
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw InputError(path, "vertex " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
    const size_t n = mesh.positions.size();
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            throw InputError(path, "triangle " + std::to_string(i / 3) + " uses vertex index " +
                                       std::to_string(mesh.indices[i]) + " but there are only " +
                                       std::to_string(n) + " vertices");
}

Mesh load_mesh(const std::string& path, const Axes& axes) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "is a directory, not a mesh file");
    if (!is_mesh_extension(path))
        throw InputError(path, "unknown file type '" + lower_extension(path) +
                                   "' (RigStudio reads .glb, .gltf, .obj, .ply, .off, .stl, .fbx, .dae, .3ds, .x and .blend)");
    glm::mat3 rotation;
    try {
        rotation = axes_to_canonical(axes);
    } catch (const std::invalid_argument& e) {
        throw InputError(path, e.what());
    }
    const std::string ext = lower_extension(path);
    Mesh mesh = read_by_extension(path, ext, axes);
    mesh.source = path;
    validate_mesh(mesh, path);
    if (mesh.normals.size() != mesh.positions.size()) compute_normals(mesh);
    apply_rotation(mesh, rotation);
    if (mesh.primitives.empty()) mesh.primitives.push_back({0, uint32_t(mesh.indices.size()), -1});
    return mesh;
}

}  // namespace rs
