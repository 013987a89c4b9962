// Small helpers for the project's JSON files (nlohmann::json).
#pragma once
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace rs {

using json = nlohmann::json;

// A float written with the fewest digits that read back to the same float, so that
// save -> load -> save gives identical files (0.1f is written "0.1", not 0.10000000149).
json float_json(float value);
json vec3_json(const glm::vec3& v);

// Reads [x, y, z] of finite numbers; throws InputError(file, "<what> ...") otherwise.
glm::vec3 read_vec3(const json& j, const std::string& file, const std::string& what);

// Parses JSON text; malformed text is an InputError naming the file and the position.
json parse_json(const std::string& text, const std::string& file);

}  // namespace rs
