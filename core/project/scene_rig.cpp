#include "core/project/scene_rig.h"
#include "core/fit/place_template.h"

#include <chrono>

namespace rs {

WidgetSet default_widgets(const Scene& scene) {
    try {
        return place_template(load_template(template_path(scene.project.template_name)), scene.bounds);
    } catch (const std::exception&) {
        return {};
    }
}

RigBuildOutput build_scene_rig(const Scene& scene, const BuildOptions& options) {
    RigBuildOutput out;
    const WidgetSet defaults = default_widgets(scene);
    const WidgetSet* defaults_ptr = defaults.size() ? &defaults : nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    const GuideContext ctx = make_guide_context(scene.mesh);
    out.checks = check_guides(scene.project.widgets, &ctx, scene.bounds, defaults_ptr);
    out.timings_ms["checks"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.result = build_rig(scene.project.widgets, defaults_ptr, options);
    out.timings_ms["skeleton"] = out.result.timings.skeleton_ms;
    out.timings_ms["modules"] = out.result.timings.modules_ms;
    out.timings_ms["build"] = out.result.timings.total_ms;
    return out;
}

}  // namespace rs
