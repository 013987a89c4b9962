// `rigstudio render PROJECT --explain CONTROL [--teach-off LIST]`: the teaching view's overlay
// for one control drawn off-screen (for slides), its explanation and numbers printed.
#pragma once
#include "core/teach/teach_switches.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

#include <string>
#include <vector>

namespace rs {

// "pole,stretch" -> those switched off; throws UsageError naming an unknown mechanism.
TeachSwitches parse_teach_off(const std::string& list);

// Evaluates the pose with the switches into state, explains the control (InputError naming
// `file` when the rig has no such control), prints the explanation to stdout and appends its
// overlay lines.
void explain_for_render(const Rig& rig, const RigPose& pose, RigState& state, const std::string& control,
                        const TeachSwitches& switches, const Camera& camera, int height, const std::string& file,
                        std::vector<OverlayLine>& overlay);

}  // namespace rs
