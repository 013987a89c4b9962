#include "app/render_explain.h"

#include "app/args.h"
#include "core/base/input_error.h"
#include "core/teach/explain.h"
#include "render/teach_overlay.h"

#include <cstdio>
#include <sstream>

namespace rs {

TeachSwitches parse_teach_off(const std::string& list) {
    TeachSwitches s;
    std::stringstream in(list);
    std::string word;
    while (std::getline(in, word, ',')) {
        if (word == "pole") s.pole = false;
        else if (word == "stretch") s.stretch = false;
        else if (word == "twist") s.twist = false;
        else if (word == "footroll" || word == "foot-roll") s.foot_roll = false;
        else if (word == "spline") s.spline = false;
        else throw UsageError("--teach-off takes pole, stretch, twist, footroll and spline (comma-separated), not '" + word + "'");
    }
    return s;
}

void explain_for_render(const Rig& rig, const RigPose& pose, RigState& state, const std::string& control,
                        const TeachSwitches& switches, const Camera& camera, int height, const std::string& file,
                        std::vector<OverlayLine>& overlay) {
    const int c = rig.find_control(control);
    if (c < 0) throw InputError(file, "the rig has no control '" + control + "'");
    const TeachEvaluation teach(rig, switches);
    evaluate(rig, pose, state, teach.options());
    const Explanation e = explain_control(rig, pose, state, c, teach.options());
    std::printf("%s\n%s\n", e.title.c_str(), e.text.c_str());
    for (const std::string& line : explanation_lines(rig, e)) std::printf("  %s\n", line.c_str());
    teach_overlay_lines(rig, state, e, camera, height, 0.2f * rig.height, overlay);
}

}  // namespace rs
