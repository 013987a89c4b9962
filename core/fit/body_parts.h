// What a mesh is made of, read from its cross-sections: the legs standing on the ground (one
// per side for a biped, a front and a hind one per side for a quadruped) and whether it has a
// tail. The template is chosen from this, not from the bounds' proportions: a long-necked
// quadruped can be taller than long, and a T-rex is a biped with a tail.
#pragma once
#include "core/fit/head_appendages.h"
#include "core/fit/track_limb.h"

#include <string>
#include <vector>

namespace rs {

struct BodyParts {
    std::string kind;  // "biped", "quadruped", or "" when no legs were recognised
    std::string why;   // when kind is "": what was missing, in words
    // Leg columns from the ground up to where each joins the body, left side (+X) then the
    // right; a biped has one per side, a quadruped the front (index 0) and the hind (1).
    std::vector<LimbTrack> left_legs, right_legs;
    bool tail = false;  // the body reaches far behind the (hind) legs
    HeadAppendages ears;  // a biped's long ears or horns rising from the skull (head_appendages.h)
    float ground = 0.0f, height = 0.0f, link = 0.0f, step = 0.0f;
};

// Fractions of the height: where feet are looked for, and the step between leg sections.
constexpr float kFootSliceFraction = 0.03f;
constexpr float kLegStepFraction = 0.01f;
// A piece of the foot slice counts as a foot when its curve is this long, relative to the
// longest piece (drops toes of the other foot, shoelaces, a tail tip on the ground).
constexpr float kFootPieceFraction = 0.25f;
// Feet on one side this far apart (fraction of the bounds' length) are a front and a hind leg.
constexpr float kFrontHindSeparation = 0.2f;
// Behind the hind feet by more than this fraction of the height: a tail.
constexpr float kTailReachFraction = 0.3f;
// Link distance between section segments, fraction of the bounds' diagonal.
constexpr float kLinkFraction = 0.004f;

BodyParts find_body_parts(const MeshSlicer& slicer);

}  // namespace rs
