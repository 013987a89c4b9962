#include "core/rig/ikfk_match.h"
#include "core/rig/evaluate.h"

#include <algorithm>

namespace rs {

namespace {

glm::mat4 parent_rest_space(const Rig& rig, const RigState& s, int node) {
    const int p = rig.nodes[node].parent;
    return (p >= 0 ? s.world[p] : glm::mat4(1.0f)) * rig.nodes[node].offset;
}

// The channels that put `control`'s node at world `w`, given its parent's world.
void set_channels(const Rig& rig, RigPose& pose, int control, const glm::mat4& parent_space, const glm::mat4& w) {
    const glm::mat4 local = glm::inverse(parent_space) * w;
    ControlChannels& ch = pose.channels[control];
    ch.translate = glm::vec3(local[3]);
    ch.rotate = quat_to_euler(glm::quat_cast(glm::mat3(local)), rig.controls[control].order, ch.rotate);
}

glm::vec3 origin_of(const glm::mat4& m) { return glm::vec3(m[3]); }

}  // namespace

void switch_to_fk(const Rig& rig, RigPose& pose, RigState& s, int module) {
    const LimbRoles& r = rig.modules[module].limb;
    if (r.ik_control < 0) return;
    evaluate(rig, pose, s);
    glm::mat4 parent_world = s.world[rig.nodes[rig.controls[r.fk_controls[0]].node].parent];
    for (int k = 0; k < 4 && r.fk_controls[k] >= 0; ++k) {
        const int node = rig.controls[r.fk_controls[k]].node;
        const glm::mat4 target = s.world[rig.deform_nodes[r.joints[k]]];
        set_channels(rig, pose, r.fk_controls[k], parent_world * rig.nodes[node].offset, target);
        parent_world = target;  // the next FK control hangs from this one, now at the joint
    }
    pose.attributes[r.ikfk] = 0.0f;
}

void switch_to_ik(const Rig& rig, RigPose& pose, RigState& s, int module) {
    const LimbRoles& r = rig.modules[module].limb;
    if (r.ik_control < 0) return;
    evaluate(rig, pose, s);
    const glm::vec3 root = origin_of(s.world[rig.deform_nodes[r.joints[0]]]);
    const glm::vec3 mid = origin_of(s.world[rig.deform_nodes[r.joints[1]]]);
    const glm::mat4 end = s.world[rig.deform_nodes[r.joints[2]]];
    const glm::mat4 ball = r.joints[3] >= 0 ? s.world[rig.deform_nodes[r.joints[3]]] : glm::mat4(1.0f);

    // IK control: where it must be for its (pivot-carried) target to sit on the end joint. A
    // hind leg's hock spring turns the target by an angle that depends on where it lands, so
    // the placement repeats with the turn the last one gave (a fixed point: the turn depends
    // only on the end's distance from the root, which the placement makes FK's). The nearer the
    // spring is to 100%, the slower it converges: 7 passes at 25%, 21 at 100% with the stifle
    // 20 degrees further bent in FK (RigBuild.HockSpringFoldsTheHockWithTheStifle); 64 at most,
    // one evaluation each.
    const int ik_node = rig.controls[r.ik_control].node;
    const glm::mat4 target = end * glm::inverse(r.end_offset);
    for (int pass = 0; pass < 64; ++pass) {
        const glm::mat4 carried = glm::inverse(s.world[ik_node]) * s.world[r.ik_target];
        set_channels(rig, pose, r.ik_control, parent_rest_space(rig, s, ik_node), target * glm::inverse(carried));
        evaluate(rig, pose, s);
        if (glm::length(origin_of(s.world[r.ik_target]) - origin_of(target)) < 1e-6f * rig.height) break;
    }

    // Pole: on the bend's side at the same distance as the rig places it; with elbow lock on,
    // exactly on the mid joint so the lock holds it there.
    const int pole_node = rig.controls[r.pole_control].node;
    const glm::vec3 line = origin_of(end) - root;
    const glm::vec3 bend = mid - (root + line * (glm::dot(mid - root, line) / std::max(glm::dot(line, line), 1e-20f)));
    const float reach = glm::length(mid - root) + glm::length(origin_of(end) - mid);
    glm::vec3 pole = origin_of(s.world[pole_node]);
    if (r.lock >= 0 && pose.attributes[r.lock] > 0.0f) pole = mid;
    else if (glm::length(bend) > 1e-4f * reach) pole = mid + glm::normalize(bend) * (0.6f * reach);
    glm::mat4 pole_world = s.world[pole_node];
    pole_world[3] = glm::vec4(pole, 1.0f);
    set_channels(rig, pose, r.pole_control, parent_rest_space(rig, s, pole_node), pole_world);
    pose.attributes[r.ikfk] = 100.0f;

    // Toes: the toe lift that turns the IK toes onto the FK toes (about their own Z).
    if (r.joints[3] >= 0 && r.toe_lift >= 0) {
        evaluate(rig, pose, s);
        const glm::quat now = glm::quat_cast(glm::mat3(s.world[rig.deform_nodes[r.joints[3]]]));
        const glm::quat want = glm::quat_cast(glm::mat3(ball));
        const SwingTwist st = swing_twist(glm::inverse(now) * want, glm::vec3(0, 0, 1));
        pose.attributes[r.toe_lift] += st.twist_deg;
    }
}

}  // namespace rs
