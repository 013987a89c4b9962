// Small helpers for the project's JSON files (nlohmann::json).
#pragma once
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace rs {

using json = nlohmann::json;

// A float written with the fewest digits that read back to the same float, so that
// save -> load -> save gives identical files (0.1f is written "0.1", not 0.10000000149).
json float_json(float value);
json vec3_json(const glm::vec3& v);

// Reads [x, y, z] of finite numbers; throws InputError(file, "<what> ...") otherwise.
glm::vec3 read_vec3(const json& j, const std::string& file, const std::string& what);

// Parses JSON text; malformed text, or nesting deeper than kMaxJsonDepth, is an InputError
// naming the file and the position.
json parse_json(const std::string& text, const std::string& file);

// No RigStudio file nests deeper than a few levels; deeper text is refused before it is parsed,
// so no recursive walk of a value (ours, nlohmann's dump, tinygltf's) can exhaust the stack.
constexpr int kMaxJsonDepth = 64;
// The deepest nesting of arrays and objects in JSON text (brackets inside strings not counted).
int json_nesting_depth(std::string_view text);

// Typed reading of an object's members. `where` names the place in the file ("widget 12",
// "joint 'L_hip_jnt'"; "" at the top level); a missing member or one of the wrong type is
// InputError(file, "WHERE: \"KEY\" must be a string"), never nlohmann's own words.
struct JsonPlace {
    const std::string& file;
    std::string where;
    [[noreturn]] void fail(const std::string& problem) const;  // InputError(file, "where: problem")
    JsonPlace at(const std::string& inner) const;              // "where: inner"
};
const json& json_object(const json& j, const JsonPlace& place);  // j itself must be an object
const json& json_member(const json& obj, const char* key, const JsonPlace& place);  // required
const json& json_array_member(const json& obj, const char* key, const JsonPlace& place);
std::string json_string(const json& obj, const char* key, const JsonPlace& place);
std::string json_string_or(const json& obj, const char* key, const std::string& fallback, const JsonPlace& place);
bool json_bool_or(const json& obj, const char* key, bool fallback, const JsonPlace& place);
// A finite number (float range); an integer in [lo, hi].
double json_number(const json& obj, const char* key, const JsonPlace& place);
int json_int_or(const json& obj, const char* key, int fallback, int lo, int hi, const JsonPlace& place);
// A value itself (an array element): a string, a finite number, an integer in [lo, hi].
std::string json_as_string(const json& j, const JsonPlace& place);
float json_as_float(const json& j, const JsonPlace& place);
int json_as_int(const json& j, int lo, int hi, const JsonPlace& place);

}  // namespace rs
