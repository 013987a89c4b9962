// Line drawings of a built rig: bones (joint to parent), and control curves whose shape tells
// their purpose and whose colour tells their side (left blue, right red, centre yellow).
#pragma once
#include "core/rig/rig.h"
#include "render/line_batch.h"

#include <vector>

namespace rs {

namespace control_colors {
inline constexpr glm::vec4 left{0.25f, 0.55f, 1.00f, 1.0f};
inline constexpr glm::vec4 right{0.95f, 0.25f, 0.25f, 1.0f};
inline constexpr glm::vec4 centre{1.00f, 0.85f, 0.15f, 1.0f};
inline constexpr glm::vec4 selected{1.00f, 1.00f, 1.00f, 1.0f};
inline constexpr glm::vec4 bone{0.75f, 0.80f, 0.85f, 1.0f};
}  // namespace control_colors

glm::vec4 control_color(const RigControl& control, bool selected);

// How a control is drawn: as usual, dimmed (the inactive side of an IK/FK limb), or not at all.
enum class ControlLook : unsigned char { Normal, Dimmed, Hidden };
glm::vec4 dimmed(const glm::vec4& color);  // towards the background grey, so it reads as "off"

void add_bones(LineBatch& lines, const Rig& rig, const RigState& state);
// One control's curve at its evaluated world transform, as pairs of segment end points (the
// same lines are drawn and picked).
void control_curve_segments(const RigControl& control, const glm::mat4& world, std::vector<glm::vec3>& out);
void add_control_curve(LineBatch& lines, const RigControl& control, const glm::mat4& world, const glm::vec4& color);
// `looks` (optional, one per control) dims or hides controls.
void add_controls(LineBatch& lines, const Rig& rig, const RigState& state, const std::vector<int>& selected,
                  const std::vector<ControlLook>* looks = nullptr);

}  // namespace rs
