// Rotation math the rig evaluates every frame: Euler angles in a chosen rotation order (Maya's
// meaning), aim frames for joints oriented from positions, swing-twist decomposition for twist
// joints, and blending of rigid transforms for IK/FK switches.
//
// Angles are DEGREES at this interface (user-facing channels), radians inside. Matrices act on
// column vectors (glm): a rotation applied first stands rightmost. No function allocates.
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rs {

// Maya rotation orders, named by the order the axes are APPLIED: XYZ rotates about X first, then
// Y, then Z, i.e. R = Rz * Ry * Rx. All three are about the parent (fixed) axes in that order,
// which is the same as intrinsic rotations about the moving axes in the reverse order.
// Whatever the order, an Euler triple is always stored as (x, y, z) angles.
enum class RotateOrder { XYZ, YZX, ZXY, XZY, YXZ, ZYX };

// q = q_last * q_middle * q_first, with q_axis = rotation by euler_deg[axis] degrees about that
// world axis; for XYZ: q = qz * qy * qx.
glm::quat euler_to_quat(glm::vec3 euler_deg, RotateOrder order);

// The inverse of euler_to_quat, in degrees. Of the two Euler triples of every rotation
// (a, b, c) and (a + 180, 180 - b, c + 180), and their copies shifted by whole turns, returns
// the one nearest `previous_deg` (sum of absolute differences): continuous angle curves when a
// solver's result is turned back into FK channels frame after frame. At gimbal lock (middle
// angle +-90 deg, where only the sum or difference of the outer angles is defined) the first
// angle keeps its previous value and the last one takes the rest. `q` need not be unit (it is
// normalized; a zero quaternion reads as identity). Solved in double precision.
glm::vec3 quat_to_euler(const glm::quat& q, RotateOrder order, glm::vec3 previous_deg = glm::vec3(0.0f));

// An orthonormal right-handed frame (columns X, Y, Z, origin) for a joint at `origin`:
//   X = sign * normalize(aim_dir)                  (sign -1: behaviour-mirrored right-side
//                                                   joints, X points away from the child)
//   Y = sign * normalize(up_hint - (up_hint . a) a)  with a = normalize(aim_dir): the direction
//                                                   perpendicular to the aim closest to up_hint
//   Z = X x Y = normalize(cross(aim_dir, up_hint))  (independent of sign)
// So a left frame F and the frame built from the mirrored inputs (M origin, M aim, M up,
// sign -1), M = diag(-1, 1, 1), are related by F_right = -M * F_left: a rotation (-M is 180 deg
// about world X), and the same local rotation numbers give mirror-image world motion.
// Fallbacks: up_hint (nearly) parallel to aim_dir or zero -> the world axis least aligned with
// the aim (ties: Y, then Z, then X); aim_dir zero -> world +X.
glm::mat4 aim_frame(glm::vec3 origin, glm::vec3 aim_dir, glm::vec3 up_hint, float sign = 1.0f);

// q = swing * twist, where twist rotates about `axis` (in the frame q acts on, i.e. the joint's
// local axis, usually X along the bone) and swing moves the axis without twisting about it:
//   twist = normalize(w, (v . n) n) for q = (w, v), n = normalize(axis);  swing = q * conj(twist).
// When q turns `axis` by 180 deg the twist is undefined and is taken as identity (swing = q).
struct SwingTwist {
    glm::quat swing{1.0f, 0.0f, 0.0f, 0.0f};
    glm::quat twist{1.0f, 0.0f, 0.0f, 0.0f};
    float twist_deg = 0.0f;  // signed twist angle about `axis`, in (-180, 180]
};
SwingTwist swing_twist(const glm::quat& q, glm::vec3 axis);

// A rigid transform: p' = rotation * p + translation.
struct RigidTransform {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};
RigidTransform to_rigid(const glm::mat4& m);  // drops scale and shear (normalizes the columns)
glm::mat4 to_mat4(const RigidTransform& t);

// IK/FK blend: translation lerp, rotation slerp along the shortest arc (b is negated when
// dot(a, b) < 0, since q and -q are the same rotation). w = 0 gives a, w = 1 gives b; w is
// clamped to [0, 1].
RigidTransform blend(const RigidTransform& a, const RigidTransform& b, float w);

}  // namespace rs
