// The placed widgets of a scene: positions in the mesh frame, with live left->right mirroring.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_template.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace rs {

struct Widget {
    WidgetDef def;
    glm::vec3 position{0.0f};
};

struct MirrorOptions {
    bool enabled = true;          // right side follows the left live
    bool centre_on_plane = true;  // centre widgets are kept at X = 0 (whether or not `enabled`)
};

class WidgetSet {
public:
    std::vector<Widget> widgets;  // parents before children
    MirrorOptions mirror;

    int find(const std::string& name) const;  // index or -1 (still right if `widgets` was edited directly)
    int mirror_of(int index) const;           // partner index or -1
    size_t size() const { return widgets.size(); }

    // Moves one widget as the user does: with mirroring on, moving a left widget moves its
    // right partner to the mirror image, a right widget is driven from its partner (so a move
    // of it moves the left one), and a centre widget is kept on the plane. A partner is always
    // set to exactly mirror_point(position). An index out of range or a non-finite position is
    // ignored (nothing moves).
    void move(int index, const glm::vec3& position);

    // "Mirror now": copies one side onto the other once (Side::Left copies left to right).
    void mirror_now(Side from);

    void rebuild_index();  // after editing `widgets` directly

private:
    std::unordered_map<std::string, int> index_;
};

glm::vec3 mirror_point(const glm::vec3& p);  // negates X (the character's left is +X)

// The per-axis factor turning a template's relative positions into metres: each axis's measure
// (height, width or length) of the bounds.
glm::vec3 template_scale(const WidgetTemplate& t, const Bounds& bounds);
// Throws InputError when the bounds cannot scale `t`: a measure used is zero, or not finite.
void check_template_scale(const WidgetTemplate& t, const Bounds& bounds);

// Places a whole-character template over the mesh bounds: relative positions scaled by the
// template's measures, from the bounds' ground centre on the mirror plane, i.e.
// (0, min.y, centre.z): X = 0 is the plane mirroring negates across, so pairs are placed as
// exact mirror images and centre widgets on it. Then fits the arms to the mesh width
// (fit_arms.h). Throws InputError for a part template or empty / non-finite bounds.
WidgetSet place_template(const WidgetTemplate& t, const Bounds& bounds);

// Adds a single-part template to a scene, attached under the widget `parent`. Names get the
// instance tag inserted after the side prefix ("L_shoulder_wdg" -> "L_tag_shoulder_wdg") so a
// part can be added more than once; positions are relative to the parent widget, scaled by the
// character bounds. Part widgets take the parent's side when the parent is L_ or R_ (under a
// right parent the part is mirrored); under a centre parent C_ widgets stay centre and L_
// widgets stay left. With mirroring on, every new left/right widget gets a generated partner at
// its mirror image (under the mirror of its parent). Modules are renamed the same way
// ("L_arm" -> "L_tag_arm"). The tag is letters and digits, or empty for no tag. Throws
// InputError, leaving the set unchanged, if the parent is missing, a name would collide, the
// tag is malformed or the template is not a part.
void add_part(WidgetSet& set, const WidgetTemplate& part, const std::string& parent,
              const std::string& tag, const Bounds& bounds);

}  // namespace rs
