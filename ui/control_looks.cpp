#include "ui/control_looks.h"

#include "core/document/ikfk_grab.h"

namespace rs {

std::vector<ControlLook> control_looks(const Document& doc, const ViewState& view) {
    if (!doc.rig()) return {};
    const Rig& rig = *doc.rig();
    if (!view.show_controls) return std::vector<ControlLook>(rig.controls.size(), ControlLook::Hidden);
    const std::vector<bool> inactive = inactive_controls(rig, doc.pose());
    std::vector<ControlLook> out(rig.controls.size(), ControlLook::Normal);
    for (size_t c = 0; c < out.size(); ++c)
        if (inactive[c]) out[c] = view.hide_inactive ? ControlLook::Hidden : ControlLook::Dimmed;
    return out;
}

}  // namespace rs
