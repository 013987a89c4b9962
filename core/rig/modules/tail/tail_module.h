// The tail ("tail"): an FK chain with curl and wave attributes posing it through driven keys.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_tail_module(ModuleRegistry& registry);

}  // namespace rs
