#include "core/rig/modules/hindLeg/hindLeg_module.h"

#include "core/rig/modules/limb/limb_build.h"

namespace rs {

namespace {

void build_hindLeg(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    LimbOptions options;
    options.leg = true;
    options.hock = true;
    build_limb(b, ctx, module, type, options);
}

}  // namespace

void register_hindLeg_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "hindLeg";
    t.traits = limb_traits({0, 0, 1}, 1);  // the hinge after the hip
    t.traits.picker_side_view = true;  // seen from its left, head to the right
    t.build = build_hindLeg;
    registry.add(t);
}

}  // namespace rs
