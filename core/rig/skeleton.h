// The skeleton built from the widgets: one joint per joint widget (pivot widgets become foot
// pivots, not joints), at the widget's position, oriented consistently:
// - X along the bone towards the chain child (right-side joints are the behaviour mirror of
//   the left, as Maya's "Mirror Joint > Behavior": their X points away from the child, so the
//   same rotation numbers move both sides the mirrored way);
// - in limb-like modules (ModuleTraits::limb_like: arms, legs, hands, fingers) Y points to where the limb folds, away
//   from its pole (the elbow's or knee's point), and Z = X x Y is the normal of the limb's plane,
//   so a positive Z rotation bends the limb; a limb too straight to tell uses the template's
//   bend, else its type's ModuleTraits::pole_direction;
// - centre joints (spine, neck, head, jaw, tail) have Z towards the character's left (+X), so
//   Z rotations pitch them and positive bends the spine forward, the tail up, the jaw open;
// - joints with no child (tips) keep their parent's orientation.
#pragma once
#include "core/widgets/widget_set.h"

#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs {

// A rig build problem that no fix-up can cover (zero-length bones); the message names the widgets.
class BuildError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Joint {
    std::string name;    // "L_elbow_jnt"
    std::string widget;  // the widget it came from, "" for joints a module adds (twist joints)
    std::string module;  // "L_arm"
    Side side = Side::Center;
    int parent = -1;     // index into Skeleton::joints, parents first
    glm::mat4 rest{1.0f};  // rest world transform: rotation (the orientation) and position
    bool deform = true;    // bound to the mesh (tips and helpers are not)
    std::string type{};    // its module's type, "arm" (from the widget: never from the module's name)
    glm::vec3 position() const { return glm::vec3(rest[3]); }
};

struct FootPivot {
    std::string name;    // "L_heel_wdg" -> pivot "L_heel"
    std::string module;  // "L_leg"
    glm::vec3 position{0.0f};
};

struct Skeleton {
    std::vector<Joint> joints;
    std::vector<FootPivot> pivots;
    std::vector<std::string> notes;  // fallbacks taken (e.g. a straight limb's bend direction)

    int find(const std::string& name) const;  // index or -1
};

// Builds the skeleton. Throws BuildError naming both widgets when a joint widget sits on its
// parent (a zero-length bone): the only widget problem that cannot be fixed up.
Skeleton build_skeleton(const WidgetSet& widgets, const WidgetSet* defaults);

}  // namespace rs
