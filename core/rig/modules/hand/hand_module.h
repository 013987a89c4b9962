// The hand ("hand"): FK finger controls and a settings gear whose attributes pose the whole
// hand through driven keys. Drawn in the picker in an inset per hand.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_hand_module(ModuleRegistry& registry);

}  // namespace rs
