// The skeleton as an export carries it: the deform joints only (no tips, controls or helper
// nodes), parents first, under one root, and each joint's transform relative to its exported
// parent as translation and rotation. Engines play back translation and rotation everywhere;
// scale on joints is what they mishandle, so none is written (stretch travels as translation).
#pragma once
#include "core/rig/skeleton.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

namespace rs {

struct ExportSkeleton {
    std::vector<int> joints;    // per exported joint: its skeleton joint, parents first
    std::vector<int> parents;   // per exported joint: the exported parent, -1 for the root
    std::vector<int> exported;  // per skeleton joint: its exported index, or its nearest exported
                                // ancestor's (where its weight goes), -1 above every deform joint
    std::vector<std::string> names;  // per exported joint, as in RigStudio
};

// The deform joints of `skeleton`. A deform joint under non-deform ones hangs from its nearest
// deform ancestor. Throws std::invalid_argument when there is no deform joint or the deform
// joints have more than one root (an export has one clean hierarchy).
ExportSkeleton export_skeleton(const Skeleton& skeleton);

struct JointTransform {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // unit
};

struct LocalPose {
    std::vector<JointTransform> local;  // per exported joint, relative to its exported parent
    double max_scale_error = 0.0;       // largest |axis length - 1| or axis shear the rig wrote
    std::string worst_joint;            // where max_scale_error was found
};

// Local transforms from world matrices per skeleton joint (the rig evaluated, or the rest):
// local = inverse(parent world) * world, computed in double, then split into a translation and
// the nearest rotation. Any scale or shear is left out and measured in max_scale_error.
LocalPose local_pose(const ExportSkeleton& skeleton, const std::vector<glm::mat4>& joint_world);

// Inverse bind matrices (inverse rest world) per exported joint, in double and made exactly
// affine (last row 0 0 0 1), as the validator requires.
std::vector<glm::dmat4> export_inverse_binds(const ExportSkeleton& exported, const Skeleton& skeleton);

// The matrix of a translation and a rotation (for reading an export back).
glm::dmat4 transform_matrix(const JointTransform& t);

}  // namespace rs
