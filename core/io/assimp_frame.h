// The unit and axes a file read by Assimp declares about itself, as one matrix into RigStudio's
// frame (metres, +Y up, facing +Z). FBX states them in its GlobalSettings, which Assimp passes on
// as scene metadata without applying them; Collada's <unit> and <up_axis> Assimp applies itself.
#pragma once
#include <glm/glm.hpp>
#include <string>

struct aiMetadata;

namespace rs {

// FBX: UnitScaleFactor is centimetres per file unit; UpAxis, FrontAxis and CoordAxis (0 X, 1 Y,
// 2 Z, each with a sign of +1 or -1) are the file's up, front and right (the character's left)
// directions. Rows of the result: scale * (right, up, front). Without `file_axes`, only the
// scale. A file without these keys gives the identity. Throws InputError(path, ...) for values
// that make no frame (a scale that is not a positive finite number, two axes alike).
glm::mat3 file_frame(const aiMetadata* metadata, bool file_axes, const std::string& path);

}  // namespace rs
