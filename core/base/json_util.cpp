#include "core/base/json_util.h"

#include "core/base/input_error.h"

#include <charconv>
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

json parse_json(const std::string& text, const std::string& file) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        std::string msg = e.what();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        throw InputError(file, "not valid JSON (" + msg + ")");
    }
}

}  // namespace rs
