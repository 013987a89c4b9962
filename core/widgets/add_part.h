// Attaching a single-part template (an arm, a tail, ...) under a widget of a scene.
#pragma once
#include "core/mesh/mesh.h"
#include "core/widgets/widget_set.h"

namespace rs {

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
