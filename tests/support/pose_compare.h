// Comparing two poses exactly, for the tests of posing and undo.
#pragma once
#include "core/rig/rig.h"

namespace rs::test {

// Every control's translate and rotate, and every attribute, bit-identical.
inline bool same_channels(const RigPose& a, const RigPose& b) {
    for (size_t c = 0; c < a.channels.size(); ++c)
        if (a.channels[c].translate != b.channels[c].translate || a.channels[c].rotate != b.channels[c].rotate) return false;
    return a.channels.size() == b.channels.size() && a.attributes == b.attributes;
}

}  // namespace rs::test
