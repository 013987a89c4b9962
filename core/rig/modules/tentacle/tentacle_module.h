// The tentacle ("tentacle"): a chain of any number of joints (3 or more) for octopus arms,
// trunks, long tails and antennae. A spline IK curve from a base control through a mid control
// to a tip control carries the chain (tentacle_steps.h), an FK chain of circles overlays it
// through an ikFk blend as the spine's does, and a settings gear poses the whole chain:
//   ikFk     percent, 0 = the spline (default), 100 = the FK chain
//   stretch  toggle, on: the chain stretches along the curve and its last joint stays on the
//            tip control; off: every segment keeps its length and the chain runs along the
//            curve as far as it reaches (exactly for joints on the rest curve, as a straight
//            chain's are; joints off the single cubic ride it at their rest offsets, so a
//            curved chain's lengths hold to within a fraction of a percent)
//   curl     degrees, every bone bends by curl / bones about its Z: the chain turns by curl
//   wave     degrees, a side-to-side wave about the joints' Y, one period along the chain
//   phase    degrees, where along the chain the wave is: animating it makes the wave travel
// Every control is zero and every attribute at its default at rest, where the joints are the
// skeleton's exactly.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_tentacle_module(ModuleRegistry& registry);

}  // namespace rs
