// Neck and head ("neck"): a spline IK neck from its base control to the head control, the
// head with a space switch, FK for the jaw.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_neck_module(ModuleRegistry& registry);

}  // namespace rs
