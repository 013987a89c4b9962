// An arm: clavicle, shoulder, elbow, wrist; IK to a hand control, a twisting forearm. Elbows point back.
// The base limb (modules/limb) builds it.
#pragma once
#include "core/rig/module_registry.h"

namespace rs {

void register_arm_module(ModuleRegistry& registry);

}  // namespace rs
