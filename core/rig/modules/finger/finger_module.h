// A finger, claw or antenna on its own ("finger"): built as an FK chain, oriented as a limb
// (it bends in a plane, knuckles up in the T-pose) and checked for straightness as a whole.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_finger_module(ModuleRegistry& registry);

}  // namespace rs
