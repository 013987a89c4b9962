// Building the rig of an open scene, as the app's Build Rig button and `rigstudio build` do:
// the guide checks, then the build from the current widgets with the template's defaults.
#pragma once
#include "core/project/scene.h"
#include "core/rig/build_rig.h"
#include "core/rig/guide_checks.h"

#include <map>
#include <string>
#include <vector>

namespace rs {

struct RigBuildOutput {
    BuildResult result;
    std::vector<GuideIssue> checks;
    std::map<std::string, double> timings_ms;  // checks, build (skeleton + modules)
};

// The template as placed on this mesh (for the bend directions of straight limbs), or empty
// when the project's template is not a bundled one.
WidgetSet default_widgets(const Scene& scene);

// Throws BuildError for zero-length bones (the checks report them first).
RigBuildOutput build_scene_rig(const Scene& scene, const BuildOptions& options = {});

}  // namespace rs
