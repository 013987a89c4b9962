#include "core/rig/modules/frontLeg/frontLeg_module.h"

#include "core/rig/modules/limb/limb_build.h"

namespace rs {

namespace {

void build_frontLeg(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    LimbOptions options;
    options.leg = true;
    build_limb(b, ctx, module, type, options);
}

}  // namespace

void register_frontLeg_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "frontLeg";
    t.traits = limb_traits({0, 0, -1}, 2);  // the hinge after the scapula and shoulder
    t.build = build_frontLeg;
    registry.add(t);
}

}  // namespace rs
