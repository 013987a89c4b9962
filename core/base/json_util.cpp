#include "core/base/json_util.h"

#include "core/base/input_error.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <cmath>
#include <cstdlib>

namespace rs {

json float_json(float value) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);  // shortest round-trip form
    *res.ptr = '\0';
    return json(std::strtod(buf, nullptr));
}

json vec3_json(const glm::vec3& v) { return json::array({float_json(v.x), float_json(v.y), float_json(v.z)}); }

glm::vec3 read_vec3(const json& j, const std::string& file, const std::string& what) {
    if (!j.is_array() || j.size() != 3) throw InputError(file, what + " must be an array of 3 numbers");
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
        if (!j[i].is_number()) throw InputError(file, what + " must be an array of 3 numbers");
        v[i] = j[i].get<float>();
        if (!std::isfinite(v[i])) throw InputError(file, what + " has a NaN or infinite coordinate");
    }
    return v;
}

int json_nesting_depth(std::string_view text) {
    int depth = 0, deepest = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return deepest;
}

json parse_json(const std::string& text, const std::string& file) {
    if (json_nesting_depth(text) > kMaxJsonDepth)
        throw InputError(file, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    try {
        return json::parse(text);
    } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e400
        std::string msg = e.what();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        if (msg.rfind("[json.exception.", 0) == 0 && msg.find("] ") != std::string::npos) msg.erase(0, msg.find("] ") + 2);
        if (msg.size() > 160) msg = msg.substr(0, 160) + "...";
        throw InputError(file, "not valid JSON (" + msg + ")");
    }
}

namespace {

const char* type_name(const json& j) {
    switch (j.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "true or false";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        case json::value_t::discarded: return "nothing";
        default: return "a number";
    }
}

std::string quoted(const char* key) { return std::string("\"") + key + "\""; }

}  // namespace

void JsonPlace::fail(const std::string& problem) const { throw InputError(file, where.empty() ? problem : where + ": " + problem); }

JsonPlace JsonPlace::at(const std::string& inner) const { return {file, where.empty() ? inner : where + ": " + inner}; }

const json& json_object(const json& j, const JsonPlace& place) {
    if (!j.is_object()) place.fail(std::string("must be an object, not ") + type_name(j));
    return j;
}

const json& json_member(const json& obj, const char* key, const JsonPlace& place) {
    json_object(obj, place);
    const auto it = obj.find(key);
    if (it == obj.end()) place.fail(quoted(key) + " is missing");
    return *it;
}

const json& json_array_member(const json& obj, const char* key, const JsonPlace& place) {
    const json& v = json_member(obj, key, place);
    if (!v.is_array()) place.fail(quoted(key) + " must be an array, not " + type_name(v));
    return v;
}

std::string json_string(const json& obj, const char* key, const JsonPlace& place) {
    const json& v = json_member(obj, key, place);
    if (!v.is_string()) place.fail(quoted(key) + " must be a string, not " + type_name(v));
    return v.get<std::string>();
}

std::string json_string_or(const json& obj, const char* key, const std::string& fallback, const JsonPlace& place) {
    return json_object(obj, place).contains(key) ? json_string(obj, key, place) : fallback;
}

bool json_bool_or(const json& obj, const char* key, bool fallback, const JsonPlace& place) {
    if (!json_object(obj, place).contains(key)) return fallback;
    const json& v = obj[key];
    if (!v.is_boolean()) place.fail(quoted(key) + " must be true or false, not " + type_name(v));
    return v.get<bool>();
}

double json_number(const json& obj, const char* key, const JsonPlace& place) {
    return json_as_float(json_member(obj, key, place), place.at(quoted(key)));
}

int json_int_or(const json& obj, const char* key, int fallback, int lo, int hi, const JsonPlace& place) {
    if (!json_object(obj, place).contains(key)) return fallback;
    return json_as_int(obj[key], lo, hi, place.at(quoted(key)));
}

std::string json_as_string(const json& j, const JsonPlace& place) {
    if (!j.is_string()) place.fail(std::string("must be a string, not ") + type_name(j));
    return j.get<std::string>();
}

float json_as_float(const json& j, const JsonPlace& place) {
    if (!j.is_number()) place.fail(std::string("must be a number, not ") + type_name(j));
    const double v = j.get<double>();
    if (!std::isfinite(v) || std::fabs(v) > std::numeric_limits<float>::max()) place.fail("must be a finite number");
    return float(v);
}

int json_as_int(const json& j, int lo, int hi, const JsonPlace& place) {
    const std::string range = " from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (!j.is_number()) place.fail("must be an integer" + range + ", not " + type_name(j));
    const double v = j.get<double>();
    if (!(v >= lo && v <= hi) || v != std::floor(v)) place.fail("must be an integer" + range);
    return int(v);
}

}  // namespace rs
