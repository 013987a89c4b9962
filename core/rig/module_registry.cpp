#include "core/rig/module_registry.h"

#include <stdexcept>

namespace rs {

// One registration function per module folder, listed by CMake (module_list.inc).
#define RS_MODULE(name) void register_##name##_module(ModuleRegistry&);
#include "module_list.inc"
#undef RS_MODULE

void ModuleRegistry::add(const ModuleType& type) {
    for (ModuleType& t : types_)
        if (t.name == type.name) {
            t = type;
            return;
        }
    types_.push_back(type);
}

const ModuleType* ModuleRegistry::find(const std::string& name) const {
    for (const ModuleType& t : types_)
        if (t.name == name) return &t;
    return nullptr;
}

const ModuleRegistry& module_registry() {
    static const ModuleRegistry registry = [] {
        ModuleRegistry r;
#define RS_MODULE(name) register_##name##_module(r);
#include "module_list.inc"
#undef RS_MODULE
        if (!r.find("chain")) throw std::logic_error("no \"chain\" module type: core/rig/modules/chain is missing");
        return r;
    }();
    return registry;
}

const ModuleType& find_module_type(const std::string& name) {
    const ModuleRegistry& r = module_registry();
    const ModuleType* t = r.find(name);
    return t ? *t : *r.find("chain");
}

}  // namespace rs
