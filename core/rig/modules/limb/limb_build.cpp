// Arms and legs, biped and quadruped, from one builder (Rigify's base limb; the arm, leg,
// frontLeg and hindLeg modules choose its options): an optional
// girdle (clavicle, scapula), an FK chain with an orient switch, an IK chain solved by the
// rotate-plane two-bone solver towards an IK control with a pole control, stretch and elbow or
// knee lock, blended into the DEF joints by an IK/FK attribute. Feet and paws add the reverse
// foot (heel, toe, banks, ball) with foot roll; hind legs add a hock pivot that keeps the
// three-segment leg's hock angle (a two-bone solve to a hock target carried by the paw);
// arms add a twisting forearm (two twist joints sharing the wrist's twist).
#include "core/rig/modules/limb/limb_build.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/modules/chain/chain_module.h"
#include "core/rig/rig_builder.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

namespace rs {

namespace {

const glm::mat3 kMirror(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));

// The hind legs' hockSpring default (percent): the hock folds by this much of the stifle's
// fold since rest (and straightens with it); at 100 the metatarsus stays parallel to the
// thigh, as in a pantograph paw. Chosen on the 16 shared characters' lifted hind legs
// (PosedDeformation, 0 to 100 tried): the most within their bound (15 at 20, 35 to 60, 90 and
// 100; Fox's front elbows exceed from 25 up, spot's hind legs below 35), then the least
// excess, then the fewest bad triangles in all.
constexpr float kHockSpring = 100.0f;

struct LimbJoints {
    int girdle = -1, upper = -1, lower = -1, end = -1, ball = -1, tip = -1;
};

bool contains(std::string text, const std::string& lower_word) {
    for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
    return text.find(lower_word) != std::string::npos;
}

bool classify(const ModuleContext& ctx, const std::vector<int>& joints, LimbJoints& out) {
    size_t i = 0;
    if (!joints.empty() && (contains(ctx.skeleton.joints[joints[0]].name, "clavicle") || contains(ctx.skeleton.joints[joints[0]].name, "scapula")))
        out.girdle = joints[i++];
    if (joints.size() < i + 3) return false;
    out.upper = joints[i];
    out.lower = joints[i + 1];
    out.end = joints[i + 2];
    if (joints.size() > i + 3) out.ball = joints[i + 3];
    if (joints.size() > i + 4) out.tip = joints[i + 4];
    return true;
}

// The foot's frame for its pivots: Z forward along the ground (ankle to toe), Y up, X = Y x Z
// (the left foot's outside); the right foot is the behaviour mirror, so roll and bank numbers
// mirror.
glm::mat4 foot_frame(glm::vec3 heel_to_toe, Side side, const glm::vec3& at) {
    if (side == Side::Right) heel_to_toe = kMirror * heel_to_toe;
    glm::vec3 z(heel_to_toe.x, 0.0f, heel_to_toe.z);
    z = glm::length(z) > 1e-6f ? glm::normalize(z) : glm::vec3(0, 0, 1);
    glm::mat3 f(glm::cross(glm::vec3(0, 1, 0), z), glm::vec3(0, 1, 0), z);
    if (side == Side::Right) f = -(kMirror * f);
    return frame_at(glm::mat4(f), at);
}

// IK controls are moved more than turned, so they mirror by orientation, not behaviour: the
// right one is the left one's mirror image with its X flipped back (M F M), which from the
// behaviour-mirrored frame -M F is a half turn about its own X (Y and Z negated). Translate Y
// then lifts a foot or a hand on both sides, and the manipulator's arrows point alike; the
// pivots below keep the behaviour frames, so roll, bank and pivot numbers still mirror.
glm::mat4 ik_control_frame(glm::mat4 frame, Side side) {
    if (side != Side::Right) return frame;
    frame[1] = -frame[1];
    frame[2] = -frame[2];
    return frame;
}

struct LimbBuild {
    RigBuilder& b;
    ModuleContext& ctx;
    const std::string& module;
    const std::string& type;
    const LimbOptions& options;
    LimbJoints j{};
    Side side = Side::Left;
    float sign = 1.0f;
    std::string prefix{};  // "L_arm"
    int settings = -1;   // control carrying the switches
    int top = -1;        // the limb's top control (clavicle, scapula or upper FK): pick-walk hub
    int ikfk = -1, stretch = -1, lock = -1, orient = -1;

    const Joint& J(int i) const { return ctx.skeleton.joints[i]; }
    glm::vec3 P(int i) const { return J(i).position(); }
    bool is_leg() const { return options.leg; }
    float chain_length() const { return glm::length(P(j.lower) - P(j.upper)) + glm::length(P(j.end) - P(j.lower)); }

    int ctrl(const std::string& part, int parent, const glm::mat4& rest, ControlSpec spec) {
        spec.name = make_name(side, part, NodeKind::Control);
        return b.add_control(module, side, parent, rest, spec);
    }

    void make_girdle() {
        if (j.girdle < 0) return;
        ControlSpec s = fk_spec("", ctx.size(0.05f), -1);
        const int c = ctrl(name_part(J(j.girdle).name), ctx.parent_node(j.girdle), J(j.girdle).rest, s);
        top = c;
        b.fk(b.node_of_control(c));
        add_deform_follow(b, ctx, j.girdle, b.node_of_control(c));
    }

    void make_settings() {
        ControlSpec s;
        s.kind = "switch";
        s.shape = ControlShape::Gear;
        s.size = ctx.size(0.025f);
        s.rotate = false;
        // Beside the wrist or ankle, outside the body: along the limb's fold side, a little away.
        const glm::vec3 out = glm::vec3(J(j.end).rest[2]) * (sign * 0.06f * ctx.height);
        settings = ctrl(type + "Settings", ctx.root_node, frame_at(J(j.end).rest, P(j.end) + out), s);
        ikfk = b.add_attribute(settings, "ikFk", AttributeUnit::Percent, 0, 100, is_leg() ? 100.0f : 0.0f);
        stretch = b.add_attribute(settings, "stretch", AttributeUnit::Toggle, 0, 1, 0);
        lock = b.add_attribute(settings, is_leg() ? "kneeLock" : "elbowLock", AttributeUnit::Percent, 0, 100, 0);
        orient = b.add_attribute(settings, "fkOrient", AttributeUnit::Choice, 0, 1, 0,
                                 {is_leg() ? "hips" : "chest", "body"});
    }

    // FK controls under an orient space: the upper joint turns with its parent (chest, hips) or
    // keeps the body's orientation; it always stays attached at the shoulder or hip.
    std::array<int, 4> make_fk() {
        const int parent = ctx.parent_node(j.upper);
        const int space = b.add_node(prefix + "FkSpace_mch", parent, Layer::Mch, J(j.upper).rest);
        SpaceStep st{space, {parent, ctx.body_node, -1}, {}, 2, orient, false, true};
        st.offsets[0] = glm::inverse(b.rig().nodes[parent].rest) * J(j.upper).rest;
        st.offsets[1] = glm::inverse(b.rig().nodes[ctx.body_node].rest) * J(j.upper).rest;
        b.add_step(st);
        std::array<int, 4> fk{-1, -1, -1, -1};
        int node = space, pick = top;  // the upper FK walks up to the clavicle, if any
        const int chain[4] = {j.upper, j.lower, j.end, j.ball};
        for (int k = 0; k < 4 && chain[k] >= 0; ++k) {
            ControlSpec s = fk_spec("", ctx.size(k == 0 ? 0.06f : 0.045f), pick);
            s.order = k == 0 ? RotateOrder::ZXY : RotateOrder::XYZ;  // twist (X) in the middle of the big swings
            const int c = ctrl(name_part(J(chain[k]).name) + "Fk", node, J(chain[k]).rest, s);
            node = b.node_of_control(c);
            b.fk(node);
            fk[k] = node;
            pick = c;
            if (top < 0) top = c;
        }
        return fk;
    }

    int make_pole() {
        const glm::vec3 pole_side = -sign * glm::vec3(J(j.lower).rest[1]);  // Y points to the fold
        ControlSpec s;
        s.kind = "pole";
        s.shape = ControlShape::Diamond;
        s.size = ctx.size(0.03f);
        s.translate = true;
        s.rotate = false;
        const glm::vec3 at = P(j.lower) + pole_side * (0.6f * chain_length());
        const int c = ctrl(type + "Pole", ctx.root_node, frame_at(glm::mat4(1.0f), at), s);
        b.fk(b.node_of_control(c));
        return b.node_of_control(c);
    }

    int pivot(const std::string& name, int parent, const glm::mat4& frame, const glm::vec3& at) {
        return b.add_node(prefix + name + "_mch", parent, Layer::Mch, frame_at(frame, at));
    }

    void drive(int node, int attr, int axis, std::initializer_list<DrivenKey> keys) {
        b.add_step(DrivenStep{node, attr, axis, make_driven_curve(std::span<const DrivenKey>(keys.begin(), keys.size()))});
    }

    glm::vec3 pivot_position(const std::string& word, const glm::vec3& fallback) const {
        for (const FootPivot& p : ctx.skeleton.pivots)
            if (p.module == module && contains(p.name, word)) return p.position;
        return fallback;
    }

    struct Foot { int ik_ctrl, target, toe_tap, toe_lift, hock_pivot = -1, hock_spring = -1; };

    // The reverse foot under the IK control: heel -> toe tip -> outer bank -> inner bank ->
    // ball -> (hock pivot) -> the IK target; the toes hang from the inner bank, so a heel
    // lift keeps them planted.
    Foot make_foot() {
        const bool hind = options.hock;
        const int ball = j.ball;
        const glm::vec3 toe_tip = j.tip >= 0 ? P(j.tip) : P(ball) + (P(ball) - P(j.end));
        const glm::mat4 frame = foot_frame(toe_tip - P(j.end), side, glm::vec3(0.0f));
        ControlSpec s;
        s.kind = "ik";
        s.shape = ControlShape::Box;
        s.size = ctx.size(0.06f);
        s.translate = true;
        s.order = RotateOrder::ZXY;  // yaw (Y) last: turning the foot never gimbals its roll
        const glm::vec3 ctrl_at = hind ? P(ball) : P(j.end);
        const int ik = ctrl(type + "Ik", ctx.root_node, frame_at(ik_control_frame(frame, side), ctrl_at), s);
        const int ik_node = b.node_of_control(ik);
        b.fk(ik_node);
        const int roll = b.add_attribute(ik, "footRoll", AttributeUnit::Degrees, -180, 180, 0);
        const int toe_lift = b.add_attribute(ik, "toeLift", AttributeUnit::Degrees, -180, 180, 0);
        const int ball_lift = b.add_attribute(ik, "ballLift", AttributeUnit::Degrees, -180, 180, 0);
        const int heel_pivot = b.add_attribute(ik, "heelPivot", AttributeUnit::Degrees, -180, 180, 0);
        const int toe_pivot = b.add_attribute(ik, "toePivot", AttributeUnit::Degrees, -180, 180, 0);
        const int bank = b.add_attribute(ik, "bank", AttributeUnit::Degrees, -180, 180, 0);
        const float brk = 30.0f;  // the toe break: roll past it pivots on the toe tip

        const glm::vec3 heel_at = pivot_position("heel", P(j.end) * glm::vec3(1, 0, 1));
        const int heel = pivot("Heel", ik_node, frame, heel_at);
        drive(heel, roll, 0, {{-180, -180}, {0, 0}});  // negative roll rocks back on the heel
        drive(heel, heel_pivot, 1, {{-180, -180}, {180, 180}});
        b.fk(heel);
        const int toe = pivot("ToeTip", heel, frame, toe_tip);
        drive(toe, roll, 0, {{brk, 0}, {180, 180 - brk}});
        drive(toe, toe_pivot, 1, {{-180, -180}, {180, 180}});
        b.fk(toe);
        // Banking rolls onto the outer edge for positive values, the inner for negative.
        const int bank_out = pivot("BankOut", toe, frame, pivot_position("bankout", P(ball)));
        drive(bank_out, bank, 2, {{0, 0}, {180, -180}});
        b.fk(bank_out);
        const int bank_in = pivot("BankIn", bank_out, frame, pivot_position("bankin", P(ball)));
        drive(bank_in, bank, 2, {{-180, 180}, {0, 0}});
        b.fk(bank_in);
        const int ball_pivot = pivot("Ball", bank_in, frame, P(ball));
        drive(ball_pivot, roll, 0, {{0, 0}, {brk, brk}});
        drive(ball_pivot, ball_lift, 0, {{-180, -180}, {180, 180}});
        b.fk(ball_pivot);
        int target_parent = ball_pivot, spring = -1;
        if (hind) {  // the hock angle: the hock target swings about the paw
            const int hock_angle = b.add_attribute(ik, "hockAngle", AttributeUnit::Degrees, -180, 180, 0);
            spring = b.add_attribute(ik, "hockSpring", AttributeUnit::Percent, 0, 100, kHockSpring);
            target_parent = pivot("Hock", ball_pivot, frame, P(ball));
            drive(target_parent, hock_angle, 0, {{-180, -180}, {180, 180}});
            b.fk(target_parent);
        }
        const int target = b.add_node(prefix + "IkTarget_mch", target_parent, Layer::Mch, J(j.end).rest);
        b.fk(target);
        const int tap = b.add_node(prefix + "ToeTap_mch", bank_in, Layer::Mch, J(ball).rest);
        drive(tap, toe_lift, 2, {{-180, -180}, {180, 180}});  // about the toes' own Z: lifts them
        b.fk(tap);
        return {ik, target, tap, toe_lift, hind ? target_parent : -1, spring};
    }

    int make_hand_ik(int& ik_control) {
        ControlSpec s;
        s.kind = "ik";
        s.shape = ControlShape::Box;
        s.size = ctx.size(0.05f);
        s.translate = true;
        s.order = RotateOrder::ZXY;
        const int ik = ctrl(type + "Ik", ctx.root_node, ik_control_frame(J(j.end).rest, side), s);
        b.fk(b.node_of_control(ik));
        ik_control = ik;
        return b.node_of_control(ik);
    }

    void build() {
        side = J(j.upper).side;
        sign = side == Side::Right ? -1.0f : 1.0f;
        prefix = std::string(side_name(side)) + "_" + type;
        b.begin_module(module, type, side);
        make_girdle();
        make_settings();
        const std::array<int, 4> fk = make_fk();
        const int pole = make_pole();
        Foot foot{-1, -1, -1, -1};
        int target = -1, ik_control = -1;
        if (j.ball >= 0) {
            foot = make_foot();
            target = foot.target;
            ik_control = foot.ik_ctrl;
        } else {
            target = make_hand_ik(ik_control);
        }
        // IK chain (MCH), solved in one step.
        const int limb_parent = ctx.parent_node(j.upper);
        const int up = b.add_node(prefix + "IkUpper_mch", limb_parent, Layer::Mch, J(j.upper).rest);
        const int lo = b.add_node(prefix + "IkLower_mch", up, Layer::Mch, J(j.lower).rest);
        const int en = b.add_node(prefix + "IkEnd_mch", lo, Layer::Mch, J(j.end).rest);
        TwoBoneIkStep ik{limb_parent, up, lo, en, target, pole, stretch, lock, sign,
                         glm::inverse(b.rig().nodes[target].rest) * J(j.end).rest};
        if (foot.hock_spring >= 0) {
            ik.spring = foot.hock_spring, ik.spring_pivot = foot.hock_pivot;
            // The turn about the pivot's X that moves the rest hock away from the hip.
            const glm::vec3 axis(b.rig().nodes[foot.hock_pivot].rest[0]);
            const glm::vec3 away = glm::cross(axis, P(j.end) - P(j.ball));
            ik.spring_sign = glm::dot(away, P(j.end) - P(j.upper)) >= 0.0f ? 1.0f : -1.0f;
            const glm::vec3 up = glm::normalize(P(j.upper) - P(j.lower)), down = glm::normalize(P(j.end) - P(j.lower));
            ik.spring_rest_angle = std::acos(std::clamp(glm::dot(up, down), -1.0f, 1.0f));
        }
        b.add_step(ik);
        int ik_ball = -1;
        if (j.ball >= 0) {
            ik_ball = b.add_node(prefix + "IkBall_mch", en, Layer::Mch, J(j.ball).rest);
            b.add_step(FollowStep{ik_ball, foot.toe_tap, glm::mat4(1.0f)});
        }
        // DEF joints: the IK/FK blend.
        const int chain[4] = {j.upper, j.lower, j.end, j.ball};
        const int iks[4] = {up, lo, en, ik_ball};
        for (int k = 0; k < 4 && chain[k] >= 0; ++k) {
            const int out = b.add_node(J(chain[k]).name, ctx.parent_node(chain[k]), Layer::Def, J(chain[k]).rest);
            b.add_step(BlendStep{fk[k], iks[k], out, ikfk});
            ctx.joint_node[chain[k]] = out;
        }
        if (j.tip >= 0) {
            const int tip = b.add_node(J(j.tip).name, ctx.parent_node(j.tip), Layer::Def, J(j.tip).rest);
            b.fk(tip);
            ctx.joint_node[j.tip] = tip;
        }
        if (options.forearm_twist) make_forearm_twist();
        LimbRoles& roles = b.rig().modules.back().limb;
        roles.joints = {j.upper, j.lower, j.end, j.ball};
        for (int k = 0; k < 4; ++k) roles.fk_controls[k] = fk[k] >= 0 ? b.rig().nodes[fk[k]].control : -1;
        roles.ik_control = ik_control;
        roles.pole_control = b.rig().nodes[pole].control;
        roles.settings_control = settings;
        roles.ik_target = target;
        roles.ikfk = ikfk;
        roles.stretch = stretch;
        roles.lock = lock;
        roles.toe_lift = foot.toe_lift;
        roles.end_offset = ik.end_offset;
        const int settings_node = b.node_of_control(settings);
        b.add_step(FollowStep{settings_node, ctx.joint_node[j.end],
                              glm::inverse(J(j.end).rest) * b.rig().nodes[settings_node].rest});
        // The limb's other controls walk up to its top one, so Up and Down stay in the limb;
        // the top one walks up to what the limb hangs from (chest, hips).
        for (int c : {settings, roles.pole_control, ik_control}) b.rig().controls[c].pick_parent = top;
    }

    // Two twist joints on the forearm take 1/3 and 2/3 of the wrist's twist about the bone, so
    // the forearm's volume follows a turning hand.
    void make_forearm_twist() {
        const int elbow = ctx.joint_node[j.lower], wrist = ctx.joint_node[j.end];
        for (int k = 1; k <= 2; ++k) {
            const float f = float(k) / 3.0f;
            Joint t;
            t.name = make_name(side, "forearmTwist" + std::to_string(k), NodeKind::Joint);
            t.module = module;
            t.type = type;
            t.side = side;
            t.parent = j.lower;
            t.rest = frame_at(J(j.lower).rest, glm::mix(P(j.lower), P(j.end), f));
            const int index = ctx.add_joint(t);
            const int node = b.add_node(t.name, elbow, Layer::Def, t.rest);
            b.add_step(TwistStep{node, elbow, wrist, f, glm::inverse(J(j.lower).rest) * J(j.end).rest});
            ctx.joint_node[index] = node;
        }
    }
};

}  // namespace

void build_limb(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type,
                const LimbOptions& options) {
    LimbBuild limb{b, ctx, module, type, options};
    if (!classify(ctx, ctx.joints_of(module), limb.j)) return build_chain_module(b, ctx, module, type);
    limb.build();
}

ModuleTraits limb_traits(const glm::vec3& pole_direction, int hinge_index) {
    ModuleTraits t;
    t.limb_like = true;
    t.has_ik = true;
    t.pole_direction = pole_direction;
    t.hinge_index = hinge_index;
    t.step_kinds = step_bit<FkStep>() | step_bit<DrivenStep>() | step_bit<TwoBoneIkStep>() | step_bit<BlendStep>() |
                   step_bit<FollowStep>() | step_bit<TwistStep>() | step_bit<SpaceStep>();
    return t;
}

}  // namespace rs
