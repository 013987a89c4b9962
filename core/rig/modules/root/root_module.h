// Root and body ("root"): the placement control on the ground and the body control at the
// hips. Everything hangs from it, so it is never removed.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_root_module(ModuleRegistry& registry);

}  // namespace rs
