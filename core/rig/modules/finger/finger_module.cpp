#include "core/rig/modules/finger/finger_module.h"

#include "core/rig/modules/chain/chain_module.h"

namespace rs {

void register_finger_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "finger";
    t.traits.limb_like = true;
    t.traits.pole_direction = {0, 1, 0};  // knuckles point up in the T-pose
    t.traits.curls_as_whole = true;
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<FollowStep>();
    t.build = build_chain_module;
    registry.add(t);
}

}  // namespace rs
