#include "core/rig/modules/leg/leg_module.h"

#include "core/rig/modules/limb/limb_build.h"

namespace rs {

namespace {

void build_leg(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    LimbOptions options;
    options.leg = true;
    build_limb(b, ctx, module, type, options);
}

}  // namespace

void register_leg_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "leg";
    t.traits = limb_traits({0, 0, 1}, 1);  // the hinge after the hip
    t.build = build_leg;
    registry.add(t);
}

}  // namespace rs
