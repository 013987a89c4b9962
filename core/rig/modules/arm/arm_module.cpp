#include "core/rig/modules/arm/arm_module.h"

#include "core/rig/modules/limb/limb_build.h"

namespace rs {

namespace {

void build_arm(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    LimbOptions options;
    options.forearm_twist = true;
    build_limb(b, ctx, module, type, options);
}

}  // namespace

void register_arm_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "arm";
    t.traits = limb_traits({0, 0, -1}, 2);  // the hinge after the clavicle and shoulder
    t.build = build_arm;
    registry.add(t);
}

}  // namespace rs
