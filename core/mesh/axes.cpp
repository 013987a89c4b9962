#include "core/mesh/axes.h"

#include <stdexcept>

namespace rs {

std::optional<glm::vec3> parse_axis(const std::string& text) {
    if (text.size() != 2 || (text[0] != '+' && text[0] != '-')) return std::nullopt;
    const float sign = text[0] == '+' ? 1.0f : -1.0f;
    switch (text[1]) {
        case 'X': case 'x': return glm::vec3(sign, 0, 0);
        case 'Y': case 'y': return glm::vec3(0, sign, 0);
        case 'Z': case 'z': return glm::vec3(0, 0, sign);
    }
    return std::nullopt;
}

glm::mat3 axes_to_canonical(const Axes& axes) {
    const auto front = parse_axis(axes.front);
    const auto up = parse_axis(axes.up);
    if (!front) throw std::invalid_argument("unknown front axis '" + axes.front + "' (use +X, -X, +Y, -Y, +Z or -Z)");
    if (!up) throw std::invalid_argument("unknown up axis '" + axes.up + "' (use +Y or +Z)");
    if (glm::dot(*front, *up) != 0.0f)
        throw std::invalid_argument("front axis " + axes.front + " and up axis " + axes.up + " must be perpendicular");
    // The character's left is up x front (right-handed, as +X = +Y x +Z).
    const glm::vec3 left = glm::cross(*up, *front);
    // Rows left, up, front: p_canonical = (dot(left,p), dot(up,p), dot(front,p)).
    return glm::transpose(glm::mat3(left, *up, *front));
}

}  // namespace rs
