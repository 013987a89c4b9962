#include "core/export/export_skeleton.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rs {

ExportSkeleton export_skeleton(const Skeleton& skeleton) {
    ExportSkeleton out;
    const size_t n = skeleton.joints.size();
    out.exported.assign(n, -1);
    for (size_t j = 0; j < n; ++j) {
        const Joint& joint = skeleton.joints[j];
        const int parent = joint.parent >= 0 ? out.exported[joint.parent] : -1;  // parents come first
        if (!joint.deform) {
            out.exported[j] = parent;  // a tip or helper: its weight (if any) goes to the deform ancestor
            continue;
        }
        if (parent < 0 && !out.joints.empty())
            throw std::invalid_argument("the deform joints have more than one root ('" + out.names[0] + "' and '" +
                                        joint.name + "'); an export needs one hierarchy");
        out.exported[j] = int(out.joints.size());
        out.joints.push_back(int(j));
        out.parents.push_back(parent);
        out.names.push_back(joint.name);
    }
    if (out.joints.empty()) throw std::invalid_argument("the rig has no deform joint to export");
    return out;
}

namespace {

// The rotation nearest to A (polar decomposition) by Newton's iteration R <- (R + R^-T) / 2,
// which converges quadratically from A for any non-singular A with positive determinant.
glm::dmat3 nearest_rotation(const glm::dmat3& a) {
    glm::dmat3 r = a;
    for (int i = 0; i < 20; ++i) {
        const glm::dmat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
        double change = 0.0;
        for (int c = 0; c < 3; ++c) change = std::max(change, glm::length(next[c] - r[c]));
        r = next;
        if (change < 1e-15) break;
    }
    return r;
}

}  // namespace

LocalPose local_pose(const ExportSkeleton& skeleton, const std::vector<glm::mat4>& joint_world) {
    LocalPose pose;
    pose.local.resize(skeleton.joints.size());
    for (size_t e = 0; e < skeleton.joints.size(); ++e) {
        const glm::dmat4 world(joint_world[skeleton.joints[e]]);
        const int p = skeleton.parents[e];
        const glm::dmat4 local = p >= 0 ? glm::inverse(glm::dmat4(joint_world[skeleton.joints[p]])) * world : world;
        const glm::dmat3 a(local);
        const glm::dmat3 r = nearest_rotation(a);
        // What the rotation leaves: S = R^T A is the identity for a rigid joint.
        const glm::dmat3 s = glm::transpose(r) * a;
        double error = 0.0;
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) error = std::max(error, std::fabs(s[c][k] - (c == k ? 1.0 : 0.0)));
        if (error > pose.max_scale_error) {
            pose.max_scale_error = error;
            pose.worst_joint = skeleton.names[e];
        }
        pose.local[e].translation = glm::dvec3(local[3]);
        pose.local[e].rotation = glm::normalize(glm::quat_cast(r));
    }
    return pose;
}

std::vector<glm::dmat4> export_inverse_binds(const ExportSkeleton& exported, const Skeleton& skeleton) {
    std::vector<glm::dmat4> out;
    for (int j : exported.joints) {
        glm::dmat4 m = glm::inverse(glm::dmat4(skeleton.joints[j].rest));
        m[0][3] = m[1][3] = m[2][3] = 0.0;  // exactly affine
        m[3][3] = 1.0;
        out.push_back(m);
    }
    return out;
}

glm::dmat4 transform_matrix(const JointTransform& t) {
    glm::dmat4 m = glm::mat4_cast(t.rotation);
    m[3] = glm::dvec4(t.translation, 1.0);
    return m;
}

}  // namespace rs
