// A quadruped hind leg: hip, stifle, hock, paw, toe, with a hock pivot in the reverse foot. Stifles point forward;
// a rig with hind legs is drawn from its side in the picker.
// The base limb (modules/limb) builds it.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_hindLeg_module(ModuleRegistry& registry);

}  // namespace rs
