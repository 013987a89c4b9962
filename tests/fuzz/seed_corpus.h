// The fuzzer's seed corpus: a small valid file of every input format RigStudio reads, made
// here (and from the bundled sample and ../shared/assets when present).
#pragma once
#include "core/rig/rig.h"
#include "core/widgets/widget_set.h"

#include <string>
#include <vector>

namespace rs::fuzz {

// Which loader reads a file.
enum class Target { Mesh, Project, Widgets, Pose, Skeleton, Weights, Template };
const char* target_name(Target t);

struct Seed {
    std::string file;  // a file name whose extension picks the loader: "cube.ply", "s.rig.json"
    Target target;
    std::string bytes;
    bool is_json;  // mutated structurally too
};

// What the widget and pose loaders apply to: the bundled quadruped's template and rig.
struct FuzzContext {
    WidgetSet widgets;
    Rig rig;
};

FuzzContext make_context();
std::vector<Seed> make_seeds(const FuzzContext& context);

}  // namespace rs::fuzz
