// The character's front and up axes in its file, so meshes from Z-up tools sit right.
// Everything inside RigStudio is +Y up, facing +Z (glTF); a mesh is rotated into that frame
// when it is loaded.
#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace rs {

struct Axes {
    std::string front = "+Z";  // one of +X -X +Y -Y +Z -Z
    std::string up = "+Y";     // one of +Y +Z (or any signed axis perpendicular to front)
};

std::optional<glm::vec3> parse_axis(const std::string& text);  // "+Z" -> (0,0,1)

// Rotation taking file coordinates to RigStudio's frame (rows: left, up, front in the file).
// Throws std::invalid_argument when an axis is unknown or front and up are not perpendicular.
glm::mat3 axes_to_canonical(const Axes& axes);

}  // namespace rs
