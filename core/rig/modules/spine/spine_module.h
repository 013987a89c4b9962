// The spine ("spine"): hips and chest controls carrying a spline IK curve, an FK chain, and
// an ikFk switch blending them.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_spine_module(ModuleRegistry& registry);

}  // namespace rs
