// A pose by names, as pose files, the project and the pose library store it: each control's
// own channels (zero at rest; translations in the character's units, rotations in degrees)
// and attributes by name. Names, not indices, so a pose outlives rebuilds of the rig and
// travels to another character built from the same template.
#pragma once
#include "core/base/json_util.h"
#include "core/rig/rig.h"

#include <map>
#include <string>

namespace rs {

struct NamedControlPose {
    glm::vec3 translate{0.0f}, rotate{0.0f};
    std::map<std::string, float> attributes;
};

struct NamedPose {
    std::map<std::string, NamedControlPose> controls;  // controls left out stay at rest
};

// {"controls": {"NAME": {"translate": [..], "rotate": [..], "attributes": {"NAME": value}}}}
json named_pose_json(const NamedPose& pose);
NamedPose named_pose_from_json(const json& j, const std::string& file);  // InputError on bad shape

// Index form for evaluation; unknown control or attribute names and values outside an
// attribute's range are InputErrors naming them.
RigPose resolve_pose(const Rig& rig, const NamedPose& pose, const std::string& file);

// The controls and attributes that differ from rest (an empty pose is the rest pose).
NamedPose capture_pose(const Rig& rig, const RigPose& pose);

// A saved pose in the project's pose library, with a thumbnail of the character in it.
struct LibraryPose {
    std::string name;
    NamedPose pose;
    std::string thumbnail_png;  // PNG bytes (base64 in the file); may be empty
};

}  // namespace rs
