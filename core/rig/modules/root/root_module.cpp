// Root and body: the placement control on the ground (moves the whole character) and the body
// control at the hips, the centre of gravity, with a movable pivot (a translate-only child
// control whose position is the body's rotation centre).
#include "core/rig/modules/root/root_module.h"

#include "core/rig/build_rig.h"
#include "core/rig/rig_builder.h"

namespace rs {

namespace {

void build_root_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    b.begin_module(module, type, Side::Center);
    const std::vector<int> joints = ctx.joints_of(module);
    const glm::mat4 ground = joints.empty() ? glm::mat4(1.0f) : frame_at(glm::mat4(1.0f), ctx.skeleton.joints[joints[0]].position());
    ControlSpec root;
    root.name = "C_root_ctrl";
    root.kind = "root";
    root.shape = ControlShape::Square;
    root.size = ctx.size(0.35f);
    root.translate = true;
    const int root_ctrl = b.add_control(module, Side::Center, -1, ground, root);
    ctx.root_node = b.node_of_control(root_ctrl);
    b.fk(ctx.root_node);

    // The body control sits at the hips (the first child joint of the root), axis-aligned.
    glm::vec3 cog = glm::vec3(ground[3]) + glm::vec3(0, 0.53f * ctx.height, 0);
    for (const Joint& j : ctx.skeleton.joints)
        if (!joints.empty() && j.parent == joints[0]) {
            cog = j.position();
            break;
        }
    ControlSpec body;
    body.name = "C_body_ctrl";
    body.kind = "body";
    body.shape = ControlShape::BodyOutline;
    body.size = ctx.size(0.22f);
    body.translate = true;
    body.order = RotateOrder::ZXY;  // yaw last: turning the body never gimbals its tilt
    body.pick_parent = root_ctrl;
    const int body_ctrl = b.add_control(module, Side::Center, ctx.root_node, frame_at(glm::mat4(1.0f), cog), body);
    ctx.body_node = b.node_of_control(body_ctrl);
    ControlSpec pivot;
    pivot.name = "C_bodyPivot_ctrl";
    pivot.kind = "pivot";
    pivot.shape = ControlShape::Arrows;
    pivot.size = ctx.size(0.05f);
    pivot.translate = true;
    pivot.rotate = false;
    pivot.pick_parent = body_ctrl;
    const int pivot_ctrl = b.add_control(module, Side::Center, ctx.body_node, frame_at(glm::mat4(1.0f), cog), pivot);
    b.add_step(FkStep{ctx.body_node, pivot_ctrl});
    b.fk(b.node_of_control(pivot_ctrl));

    for (int j : joints) add_deform_follow(b, ctx, j, ctx.root_node);
}

}  // namespace

void register_root_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "root";
    t.traits.removable = false;
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<FollowStep>();
    t.build = build_root_module;
    registry.add(t);
}

}  // namespace rs
