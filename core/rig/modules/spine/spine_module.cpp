// The spine (paper 7, Algorithm 1; Rigify's spine): a hips control and a chest control under
// the body, moving independently (rotating the hips never moves the chest), that carry the
// ends of a spline IK curve through the spine joints (7.3: stretching by S = C / C0 when the
// "stretch" toggle is on); an FK chain of controls from the body up to the chest; and a settings
// gear with the "ikFk" switch blending the two chains into the DEF joints.
//
// Stages, in Rigify's order: make the controls, make the FK chain, make the spline IK mechanism
// (MCH, modules/spline), make the DEF joints (blends), then the settings follow the chest.
#include "core/rig/modules/spine/spine_module.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/modules/chain/chain_module.h"
#include "core/rig/modules/spline/spline_chain.h"
#include "core/rig/rig_builder.h"

namespace rs {

namespace {

struct SpineBuild {
    RigBuilder& b;
    ModuleContext& ctx;
    const std::string& module;
    const std::string& type;
    std::vector<int> joints;  // hips (pelvis) .. chest
    int body_control = -1;
    int hips = -1, chest = -1, settings = -1;  // controls
    int ikfk = -1, stretch = -1;               // attributes
    std::vector<int> fk{};                     // FK control node per joint (joint 0: none)

    const Joint& J(int i) const { return ctx.skeleton.joints[joints[i]]; }
    int count() const { return int(joints.size()); }

    int control(const std::string& part, const std::string& kind, ControlShape shape, int parent, const glm::mat4& rest,
                float size, bool translate, int pick) {
        ControlSpec s;
        s.name = make_name(Side::Center, part, NodeKind::Control);
        s.kind = kind;
        s.shape = shape;
        s.size = size;
        s.translate = translate;
        s.rotate = true;
        // In the joints' frames X runs up the spine (twist), Y forward (side bend), Z to the
        // left (forward bend). Side bends stay small, so Y goes in the middle: bending forward
        // (applied last, about the parent's axis) and twisting never gimbal.
        s.order = RotateOrder::XYZ;
        s.pick_parent = pick;
        return b.add_control(module, Side::Center, parent, rest, s);
    }

    // Hips and chest: the spline's end controls (boxes), translating and rotating, both
    // directly under the body so each moves without the other.
    void make_controls() {
        body_control = ctx.body_node >= 0 ? b.rig().nodes[ctx.body_node].control : -1;
        const int parent = ctx.body_node >= 0 ? ctx.body_node : ctx.parent_node(joints[0]);
        hips = control(name_part(J(0).name), "hips", ControlShape::Box, parent, J(0).rest, ctx.size(0.085f), true, body_control);
        b.fk(b.node_of_control(hips));
        chest = control(name_part(J(count() - 1).name), "chest", ControlShape::Box, parent, J(count() - 1).rest,
                        ctx.size(0.095f), true, body_control);
        b.fk(b.node_of_control(chest));

        // The settings gear sits off the back at the chest (the chest frame's -Y is the back for
        // the upright biped and up for the quadruped) and rides the chest joint (see finish()).
        ControlSpec s;
        s.name = make_name(Side::Center, "spineSettings", NodeKind::Control);
        s.kind = "switch";
        s.shape = ControlShape::Gear;
        s.size = ctx.size(0.025f);
        s.rotate = false;
        s.pick_parent = chest;
        const glm::vec3 back = -glm::vec3(J(count() - 1).rest[1]);
        settings = b.add_control(module, Side::Center, parent, frame_at(J(count() - 1).rest, J(count() - 1).position() + back * ctx.size(0.16f)), s);
        // ikFk: 0 = the spline IK (the paper's spine, the default), 100 = the FK chain.
        ikfk = b.add_attribute(settings, "ikFk", AttributeUnit::Percent, 0, 100, 0);
        // stretch: on, the spine stretches with its curve (S = C / C0); off, it keeps its length.
        stretch = b.add_attribute(settings, "stretch", AttributeUnit::Toggle, 0, 1, 1);
    }

    // FK: one circle per joint above the hips, chained from the body (paper 7.2, steps 9-13).
    void make_fk() {
        fk.assign(joints.size(), -1);
        int parent = ctx.body_node >= 0 ? ctx.body_node : ctx.parent_node(joints[0]);
        int pick = body_control;
        for (int i = 1; i < count(); ++i) {
            const int c = control(name_part(J(i).name) + "Fk", "fk", ControlShape::Circle, parent, J(i).rest,
                                  ctx.size(0.11f), false, pick);
            parent = fk[i] = b.node_of_control(c);
            b.fk(parent);
            pick = c;
        }
    }

    // IK: the curve from the hips control to the chest control, and per joint an MCH node at
    // the joint's rest frame riding its curve node.
    std::vector<int> make_ik() {
        const std::vector<int> curve = add_spline_ik(b, ctx, "C_spine", joints, b.node_of_control(hips),
                                                     b.node_of_control(chest), stretch, -1);
        std::vector<int> ik(joints.size(), -1);
        for (int i = 1; i < count(); ++i) {
            ik[i] = b.add_node("C_" + name_part(J(i).name) + "Ik_mch", curve[i], Layer::Mch, J(i).rest);
            b.fk(ik[i]);
        }
        return ik;
    }

    // DEF: the hips joint follows the hips control in both modes; the others blend IK -> FK.
    void make_deform(const std::vector<int>& ik) {
        add_deform_follow(b, ctx, joints[0], b.node_of_control(hips));
        for (int i = 1; i < count(); ++i) {
            const int out = b.add_node(J(i).name, ctx.parent_node(joints[i]), Layer::Def, J(i).rest);
            b.add_step(BlendStep{ik[i], fk[i], out, ikfk});
            ctx.joint_node[joints[i]] = out;
        }
        ctx.chest_node = ctx.joint_node[joints.back()];
    }

    void finish() {
        const int node = b.node_of_control(settings);
        b.add_step(FollowStep{node, ctx.chest_node, glm::inverse(J(count() - 1).rest) * b.rig().nodes[node].rest});
    }

    void build() {
        b.begin_module(module, type, Side::Center);
        make_controls();
        make_fk();
        const std::vector<int> ik = make_ik();
        make_deform(ik);
        finish();
    }
};

// The spine is one chain, each joint the parent of the next, of 3 to 16 joints.
bool is_chain(const Skeleton& skel, const std::vector<int>& joints) {
    if (joints.size() < 3 || joints.size() > 16) return false;
    for (size_t i = 1; i < joints.size(); ++i)
        if (skel.joints[joints[i]].parent != joints[i - 1]) return false;
    return true;
}

void build_spine_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    SpineBuild spine{b, ctx, module, type, ctx.joints_of(module)};
    if (!is_chain(ctx.skeleton, spine.joints)) return build_chain_module(b, ctx, module, type);
    spine.build();
}

}  // namespace

void register_spine_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "spine";
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<BlendStep>() | step_bit<FollowStep>() | step_bit<SplineIkStep>();
    t.build = build_spine_module;
    registry.add(t);
}

}  // namespace rs
