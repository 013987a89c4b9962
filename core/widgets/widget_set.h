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
    bool locked = false;  // the user placed it (dragged or typed): Auto-fit keeps it where it is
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

}  // namespace rs
