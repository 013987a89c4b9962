#include "core/export/fbx_export.h"

#include "core/base/atomic_write.h"
#include "core/base/input_error.h"
#include "core/export/fbx_scene.h"

#include <filesystem>
#include <limits>
#include <stdexcept>

namespace rs {

namespace {

ExportContent prepare_fbx(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    if (!is_fbx_path(path)) throw InputError(path, "an FBX export is written as .fbx");
    // Polygon corners are int32 in FBX, with the polygon's last stored as -(index + 1).
    if (input.mesh.vertex_count() >= size_t(std::numeric_limits<int32_t>::max()))
        throw InputError(path, "too many vertices for FBX (" + std::to_string(input.mesh.vertex_count()) + ")");
    ExportContent c = prepare_export(input, options, path);
    c.report.project_in_file = false;
    c.clips.insert(c.clips.end(), input.baked.begin(), input.baked.end());  // the baked clips are takes too
    return c;
}

}  // namespace

ExportReport plan_fbx_export(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    return prepare_fbx(input, options, path).report;
}

ExportReport write_fbx_export(const ExportInput& input, const ExportOptions& options, const std::string& path) {
    ExportContent c = prepare_fbx(input, options, path);
    const std::string stem = std::filesystem::path(input.mesh.source).stem().string();
    std::string bytes;
    try {
        bytes = encode_fbx(fbx_scene(input.mesh, c, stem.empty() ? "body" : stem));
    } catch (const std::length_error& e) {
        throw InputError(path, e.what());
    }
    write_file_atomic(path, bytes);
    c.report.bytes = bytes.size();
    return c.report;
}

}  // namespace rs
