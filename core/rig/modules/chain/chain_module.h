// The FK chain ("chain"): one FK control per joint, chained like the joints. The build of
// every type nobody registered (ears, a jaw, an added part), and the fallback of the modules
// whose joints do not fit their layout.
#pragma once
#include "core/rig/module_registry.h"

#include <string>

namespace rs {

void build_chain_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type);
void register_chain_module(ModuleRegistry& registry);

}  // namespace rs
