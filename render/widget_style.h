// How widgets look (the paper's guide: a sphere wrapped in two rings, a line to its parent):
// sizes scale with the character, colours tell editable from mirrored.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

#include <glm/glm.hpp>

namespace rs {

namespace widget_colors {
inline constexpr glm::vec4 editable{0.90f, 0.12f, 0.10f, 1.0f};   // left and centre: red, as in the paper
inline constexpr glm::vec4 mirrored{0.96f, 0.62f, 0.70f, 1.0f};   // right side, following the left: pale pink
inline constexpr glm::vec4 selected{1.00f, 0.85f, 0.10f, 1.0f};   // the selection: yellow
inline constexpr glm::vec4 link{0.92f, 0.92f, 0.92f, 0.9f};       // line to the parent
}  // namespace widget_colors

// Sphere radius: about 1.1% of the character's largest dimension; pivots are smaller.
float widget_radius(const Bounds& bounds, const WidgetDef& def);

// The colour a widget is drawn with (selection wins, then side).
glm::vec4 widget_color(const WidgetSet& set, int index, int selected);
glm::vec4 widget_color(const WidgetSet& set, int index, bool selected);

}  // namespace rs
