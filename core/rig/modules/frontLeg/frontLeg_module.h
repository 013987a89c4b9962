// A quadruped front leg: scapula, shoulder, elbow, carpus, paw, toe with a reverse foot. Elbows point back.
// The base limb (modules/limb) builds it.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_frontLeg_module(ModuleRegistry& registry);

}  // namespace rs
