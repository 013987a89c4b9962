#include "core/pose/named_pose.h"

#include "core/base/input_error.h"

#include <cmath>

namespace rs {

json named_pose_json(const NamedPose& pose) {
    json controls = json::object();
    for (const auto& [name, c] : pose.controls) {
        json entry = json::object();
        if (c.translate != glm::vec3(0.0f)) entry["translate"] = vec3_json(c.translate);
        if (c.rotate != glm::vec3(0.0f)) entry["rotate"] = vec3_json(c.rotate);
        if (!c.attributes.empty()) {
            json attrs = json::object();
            for (const auto& [attr, v] : c.attributes) attrs[attr] = float_json(v);
            entry["attributes"] = attrs;
        }
        controls[name] = entry;
    }
    return json{{"controls", controls}};
}

NamedPose named_pose_from_json(const json& j, const std::string& file) {
    if (!j.is_object() || !j.contains("controls") || !j["controls"].is_object())
        throw InputError(file, "not a pose (no \"controls\" object)");
    NamedPose pose;
    for (const auto& [name, value] : j["controls"].items()) {
        if (!value.is_object()) throw InputError(file, "control '" + name + "' must be an object");
        NamedControlPose& c = pose.controls[name];
        if (value.contains("translate")) c.translate = read_vec3(value["translate"], file, "'" + name + "' translate");
        if (value.contains("rotate")) c.rotate = read_vec3(value["rotate"], file, "'" + name + "' rotate");
        if (!value.contains("attributes")) continue;
        if (!value["attributes"].is_object()) throw InputError(file, "'" + name + "' attributes must be an object");
        for (const auto& [attr, v] : value["attributes"].items()) {
            const float x = v.is_number() ? v.get<float>() : NAN;
            if (!std::isfinite(x)) throw InputError(file, "'" + name + "." + attr + "' must be a number");
            c.attributes[attr] = x;
        }
    }
    return pose;
}

RigPose resolve_pose(const Rig& rig, const NamedPose& named, const std::string& file) {
    RigPose pose = rest_pose(rig);
    for (const auto& [name, c] : named.controls) {
        const int ci = rig.find_control(name);
        if (ci < 0) throw InputError(file, "the rig has no control '" + name + "'");
        pose.channels[ci] = {c.translate, c.rotate};
        for (const auto& [attr, x] : c.attributes) {
            const int a = rig.find_attribute(ci, attr);
            if (a < 0) throw InputError(file, "control '" + name + "' has no attribute '" + attr + "'");
            const RigAttribute& at = rig.attributes[a];
            if (!(x >= at.min && x <= at.max))
                throw InputError(file, "'" + name + "." + attr + "' must be a number from " + std::to_string(at.min) + " to " +
                                           std::to_string(at.max));
            pose.attributes[a] = x;
        }
    }
    return pose;
}

NamedPose capture_pose(const Rig& rig, const RigPose& pose) {
    NamedPose named;
    for (size_t c = 0; c < rig.controls.size(); ++c) {
        const RigControl& ctrl = rig.controls[c];
        NamedControlPose entry{pose.channels[c].translate, pose.channels[c].rotate, {}};
        for (int a : ctrl.attributes)
            if (pose.attributes[a] != rig.attributes[a].default_value) entry.attributes[rig.attributes[a].name] = pose.attributes[a];
        if (entry.translate != glm::vec3(0.0f) || entry.rotate != glm::vec3(0.0f) || !entry.attributes.empty())
            named.controls[ctrl.name] = entry;
    }
    return named;
}

}  // namespace rs
