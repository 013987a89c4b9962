// A biped whose body is carried horizontally (a T-rex, a bird, a raptor): the torso runs from
// the hips forward to the neck, so its middle is read from front-to-back (Z) sections rather
// than horizontal ones, and the neck and head follow the sections back from the snout.
#pragma once
#include "core/fit/body_parts.h"
#include "core/fit/fit_tools.h"

namespace rs {

// Whether the torso lies along Z: the horizontal section halfway between the crotch and the
// top reaches further front to back than the body rises above the crotch (an upright torso's
// section is a fraction of that). A ratio of 1, not tuned: the 14 characters are far from it.
bool torso_is_horizontal(const MeshSlicer& slicer, const BodyParts& parts, float crotch);

// The middle of the body's Z section at `z` above `y_min` (the legs' tops): halfway between the
// section's bottom (not below y_min) and its top, on the mirror plane. `found` false when no
// section crosses the mirror plane above y_min there.
glm::vec3 body_section_middle(const MeshSlicer& slicer, float link, float z, float y_min, bool& found);

// The spine from `hips` forward to the chest over `shoulder` (the arm's root; the template's
// proportions when no arm was found), each joint in the middle of its Z section; then the neck
// and head along the sections followed back from the snout, the jaw carried with the head.
void fit_horizontal_spine(FitTarget& t, const MeshSlicer& slicer, const BodyParts& parts, float crotch, const glm::vec3& hips,
                          const glm::vec3* shoulder);

}  // namespace rs
