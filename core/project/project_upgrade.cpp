#include "core/project/project_upgrade.h"

#include "core/base/names.h"

#include <set>

namespace rs {

namespace {

constexpr float kFormat1HockSpring = 28.0f;

// The IK controls of the project's hind legs, by the names the limb module gives them.
std::set<std::string> hind_leg_ik_controls(const WidgetSet& widgets) {
    std::set<std::string> out;
    for (const Widget& w : widgets.widgets)
        if (w.def.type == "hindLeg") out.insert(make_name(w.def.side, "hindLegIk", NodeKind::Control));
    return out;
}

void keep_hock_spring(NamedPose& pose, const std::set<std::string>& controls) {
    for (const std::string& c : controls) pose.controls[c].attributes.try_emplace("hockSpring", kFormat1HockSpring);
}

void keep_hock_spring(Clip& clip, const std::set<std::string>& controls) {
    for (const std::string& c : controls) {
        const auto anim = clip.controls.find(c);
        if (anim == clip.controls.end() || anim->second.attributes.count("hockSpring")) continue;
        anim->second.attributes["hockSpring"].set_key(float(clip.start), kFormat1HockSpring, Interpolation::Stepped);
    }
}

}  // namespace

void upgrade_project(Project& project, int format_version) {
    if (format_version >= 2) return;
    const std::set<std::string> controls = hind_leg_ik_controls(project.widgets);
    if (controls.empty()) return;
    keep_hock_spring(project.pose, controls);
    for (LibraryPose& entry : project.library) keep_hock_spring(entry.pose, controls);
    for (Clip& clip : project.clips) keep_hock_spring(clip, controls);
}

}  // namespace rs
