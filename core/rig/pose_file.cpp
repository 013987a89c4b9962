#include "core/rig/pose_file.h"

#include "core/io/atomic_write.h"
#include "core/io/input_error.h"
#include "core/io/json_util.h"

#include <cmath>

namespace rs {

RigPose load_pose(const Rig& rig, const std::string& path) {
    const json j = parse_json(read_text_file(path), path);
    if (!j.is_object() || !j.contains("controls") || !j["controls"].is_object())
        throw InputError(path, "not a pose file (no \"controls\" object)");
    RigPose pose = rest_pose(rig);
    for (const auto& [name, value] : j["controls"].items()) {
        const int c = rig.find_control(name);
        if (c < 0) throw InputError(path, "the rig has no control '" + name + "'");
        if (value.contains("translate")) pose.channels[c].translate = read_vec3(value["translate"], path, "'" + name + "' translate");
        if (value.contains("rotate")) pose.channels[c].rotate = read_vec3(value["rotate"], path, "'" + name + "' rotate");
        if (!value.contains("attributes")) continue;
        for (const auto& [attr, v] : value["attributes"].items()) {
            const int a = rig.find_attribute(c, attr);
            if (a < 0) throw InputError(path, "control '" + name + "' has no attribute '" + attr + "'");
            const RigAttribute& at = rig.attributes[a];
            const float x = v.is_number() ? v.get<float>() : NAN;
            if (!(x >= at.min && x <= at.max))
                throw InputError(path, "'" + name + "." + attr + "' must be a number from " + std::to_string(at.min) + " to " +
                                           std::to_string(at.max));
            pose.attributes[a] = x;
        }
    }
    return pose;
}

}  // namespace rs
