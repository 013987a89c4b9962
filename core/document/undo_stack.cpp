#include "core/document/undo_stack.h"

namespace rs {

bool same_widgets(const WidgetSet& a, const WidgetSet& b) {
    if (a.size() != b.size() || a.mirror.enabled != b.mirror.enabled ||
        a.mirror.centre_on_plane != b.mirror.centre_on_plane)
        return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (a.widgets[i].def.name != b.widgets[i].def.name || a.widgets[i].position != b.widgets[i].position ||
            a.widgets[i].locked != b.widgets[i].locked)
            return false;
    return true;
}

bool same_pose(const RigPose& a, const RigPose& b) {
    if (a.channels.size() != b.channels.size() || a.attributes != b.attributes) return false;
    for (size_t i = 0; i < a.channels.size(); ++i)
        if (a.channels[i].translate != b.channels[i].translate || a.channels[i].rotate != b.channels[i].rotate) return false;
    return true;
}

}  // namespace rs
