// A biped leg: hip, knee, ankle, ball, toe with a reverse foot. Knees point forward.
// The base limb (modules/limb) builds it.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_leg_module(ModuleRegistry& registry);

}  // namespace rs
