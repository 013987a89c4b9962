#include "core/rig/build_report.h"

namespace rs {

namespace {

const char* rotate_order_name(RotateOrder order) {
    switch (order) {
        case RotateOrder::XYZ: return "xyz";
        case RotateOrder::YZX: return "yzx";
        case RotateOrder::ZXY: return "zxy";
        case RotateOrder::XZY: return "xzy";
        case RotateOrder::YXZ: return "yxz";
        case RotateOrder::ZYX: return "zyx";
    }
    return "";
}

const char* unit_name(AttributeUnit unit) {
    switch (unit) {
        case AttributeUnit::Degrees: return "degrees";
        case AttributeUnit::Percent: return "percent";
        case AttributeUnit::Toggle: return "toggle";
        case AttributeUnit::Choice: return "choice";
        case AttributeUnit::Distance: return "distance";
    }
    return "";
}

json joints_json(const Skeleton& skel) {
    json out = json::array();
    for (const Joint& j : skel.joints)
        out.push_back({{"name", j.name}, {"parent", j.parent >= 0 ? json(skel.joints[j.parent].name) : json(nullptr)},
                       {"position", vec3_json(j.position())}, {"module", j.module}, {"deform", j.deform}});
    return out;
}

json controls_json(const Rig& rig) {
    json out = json::array();
    for (const RigControl& c : rig.controls) {
        json attrs = json::array();
        for (int a : c.attributes) {
            const RigAttribute& at = rig.attributes[a];
            json aj = {{"name", at.name}, {"unit", unit_name(at.unit)}, {"min", float_json(at.min)},
                       {"max", float_json(at.max)}, {"default", float_json(at.default_value)}};
            if (!at.choices.empty()) aj["choices"] = at.choices;
            attrs.push_back(aj);
        }
        out.push_back({{"name", c.name}, {"kind", c.kind}, {"shape", shape_name(c.shape)}, {"side", side_name(c.side)},
                       {"module", c.module}, {"rotate_order", rotate_order_name(c.order)},
                       {"pick_parent", c.pick_parent >= 0 ? json(rig.controls[c.pick_parent].name) : json(nullptr)},
                       {"attributes", attrs}});
    }
    return out;
}

}  // namespace

json build_report_json(const std::string& template_name, const BuildResult& result, const std::vector<GuideIssue>& checks,
                       const std::map<std::string, double>& timings_ms) {
    json modules = json::array();
    for (const RigModule& m : result.rig.modules)
        modules.push_back({{"name", m.name}, {"type", m.type}, {"side", side_name(m.side)}});
    json check_list = json::array();
    for (const GuideIssue& g : checks)
        check_list.push_back({{"widget", g.widget}, {"kind", g.kind}, {"severity", severity_name(g.severity)},
                              {"message", g.message}, {"fix", g.fix}});
    json timings = json::object();
    for (const auto& [stage, ms] : timings_ms) timings[stage] = ms;
    return {{"template", template_name},
            {"joints", joints_json(result.rig.skeleton)},
            {"controls", controls_json(result.rig)},
            {"modules", modules},
            {"checks", check_list},
            {"notes", result.notes},
            {"timings_ms", timings}};
}

}  // namespace rs
