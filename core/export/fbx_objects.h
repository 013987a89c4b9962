// FBX's object graph, as an export builds it: objects (Geometry, Model, Deformer, Pose,
// Material, Texture, Video, AnimationStack...) with unique 64-bit ids under "Objects", the
// links between them under "Connections" ("OO" child to parent, "OP" child to a parent's
// property; id 0 is the scene root), a count per object type for "Definitions", and FBX's
// conventions for properties (Properties70 "P" records), rotations and time.
#pragma once
#include "core/export/fbx_binary.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <string>

namespace rs {

constexpr int64_t kFbxSecond = 46186158000;  // FBX time units ("KTime") per second

class FbxObjects {
public:
    // A new object record `type` (id, "name\0\1Class", `subclass`), filled by the caller.
    FbxRecord& add(const std::string& type, const std::string& name, const std::string& cls, const std::string& subclass,
                   int64_t* id);
    void connect(int64_t child, int64_t parent);                                // "OO"
    void connect(int64_t child, int64_t parent, const std::string& property);  // "OP"

    FbxRecord take_objects() { return std::move(objects_); }
    FbxRecord take_connections() { return std::move(connections_); }
    const std::map<std::string, int>& counts() const { return counts_; }

private:
    FbxRecord objects_{"Objects"}, connections_{"Connections"};
    std::map<std::string, int> counts_;
    int64_t next_id_ = 1000000;  // FBX SDK files use large ids; any unique non-zero ones do
};

// Properties70 entries: P "name" "type" "label" "flags" values...
FbxRecord& fbx_p_int(FbxRecord& props, const std::string& name, int32_t v);
FbxRecord& fbx_p_enum(FbxRecord& props, const std::string& name, int32_t v);
FbxRecord& fbx_p_double(FbxRecord& props, const std::string& name, double v);
FbxRecord& fbx_p_string(FbxRecord& props, const std::string& name, const std::string& v);
FbxRecord& fbx_p_time(FbxRecord& props, const std::string& name, int64_t v);
FbxRecord& fbx_p_color(FbxRecord& props, const std::string& name, glm::dvec3 v);       // "Color", animatable
FbxRecord& fbx_p_number(FbxRecord& props, const std::string& name, double v);          // "Number", animatable
FbxRecord& fbx_p_vector(FbxRecord& props, const std::string& type, glm::dvec3 v);      // "Lcl Translation" ...

// A unit quaternion as FBX's default rotation order eEulerXYZ, in degrees: R = Rz(z) Ry(y) Rx(x),
// x applied first. At y = +-90 degrees (gimbal lock) z is 0 and x carries the rest.
glm::dvec3 fbx_euler_xyz_degrees(const glm::dquat& q);

// A matrix as FBX stores it: 16 doubles, column by column (as glm holds it).
std::vector<double> fbx_matrix(const glm::dmat4& m);

}  // namespace rs
