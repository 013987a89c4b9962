#include "core/io/assimp_frame.h"

#include "core/base/input_error.h"

#include <assimp/scene.h>  // metadata.h needs the types scene.h brings first

#include <cmath>
#include <optional>

namespace rs {

namespace {

// A number under `key`, whichever numeric type the importer stored it as.
std::optional<double> number(const aiMetadata& m, const char* key) {
    for (unsigned i = 0; i < m.mNumProperties; ++i) {
        if (std::string(m.mKeys[i].C_Str()) != key || !m.mValues[i].mData) continue;
        const void* d = m.mValues[i].mData;
        switch (m.mValues[i].mType) {
            case AI_INT32: return *static_cast<const int32_t*>(d);
            case AI_UINT64: return double(*static_cast<const uint64_t*>(d));
            case AI_FLOAT: return *static_cast<const float*>(d);
            case AI_DOUBLE: return *static_cast<const double*>(d);
            default: return std::nullopt;
        }
    }
    return std::nullopt;
}

// The signed unit vector of FBX axis `name` (UpAxis and UpAxisSign...), or `fallback`.
glm::vec3 fbx_axis(const aiMetadata& m, const std::string& name, int fallback, const std::string& path) {
    const double axis = number(m, name.c_str()).value_or(fallback);
    const double sign = number(m, (name + "Sign").c_str()).value_or(1.0);
    if (axis != 0.0 && axis != 1.0 && axis != 2.0)
        throw InputError(path, name + " is " + std::to_string(axis) + ", not 0, 1 or 2 (X, Y or Z)");
    glm::vec3 v(0.0f);
    v[int(axis)] = sign < 0.0 ? -1.0f : 1.0f;
    return v;
}

}  // namespace

glm::mat3 file_frame(const aiMetadata* metadata, bool file_axes, const std::string& path) {
    if (!metadata) return glm::mat3(1.0f);
    const aiMetadata& m = *metadata;
    const double unit_cm = number(m, "UnitScaleFactor").value_or(100.0);
    if (!std::isfinite(unit_cm) || unit_cm <= 0.0 || unit_cm > 1e9)
        throw InputError(path, "UnitScaleFactor is " + std::to_string(unit_cm) + ", not a positive number of centimetres");
    const float scale = float(unit_cm / 100.0);
    if (!file_axes || !number(m, "UpAxis")) return glm::mat3(scale);
    // Defaults are FBX's own (Y up, Z front, X right) for a file that names only some.
    const glm::vec3 right = fbx_axis(m, "CoordAxis", 0, path), up = fbx_axis(m, "UpAxis", 1, path),
                    front = fbx_axis(m, "FrontAxis", 2, path);
    if (glm::dot(right, up) != 0.0f || glm::dot(right, front) != 0.0f || glm::dot(up, front) != 0.0f)
        throw InputError(path, "the file's UpAxis, FrontAxis and CoordAxis are not three different axes");
    // glm is column-major: the rows (right, up, front) are the columns of the transpose.
    return scale * glm::transpose(glm::mat3(right, up, front));
}

}  // namespace rs
