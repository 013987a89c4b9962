// The hand (paper 9.6): an FK circle per finger joint (tips have none) under the wrist, and a
// settings gear, L_hand_ctrl / R_hand_ctrl (kind "switch"), whose attributes pose the whole hand
// through driven keys (set driven key, 9.6: keys at rest and at the full value, monotone cubic
// in between, see driven_curve.h). All are degrees, -180..180, 0 at rest; the full pose is
// reached at +90 (and a lesser opposite pose at -90), values beyond hold it:
//   curl          every finger joint about its Z (towards the palm); +90 is a fist
//   scrunch       the first joint back, the others forward (fingertips pressed on a table)
//   relax         a graduated curl, the index least, the pinky most
//   cup           the ring (half) and pinky (fully) fingers roll about the hand's length,
//                 towards the palm, pivoting at the wrist (the metacarpal arch)
//   spread        the fingers fan apart about their first joints' Y (the index and pinky
//                 most, in proportion to their distance from the hand's centre line)
//   midSpread     the same fan at the second joints
//   thumbCurl     the thumb joints about Z; thumbScrunch as scrunch for the thumb;
//   thumbSpread   the thumb's first joint about its Y, away from the index finger
//   twist         every finger's first joint about its X (the finger's length)
//   lean          every finger's first joint about its Y, towards the thumb
// Positive values bend the same way on both hands (the joints are behaviour-mirrored), so a
// mirrored hand pose is the same numbers.
//
// Where the driven rotation goes: DrivenStep writes driven[node] and the FkStep of that node
// applies it after the control's channels (world = parent * offset * channels * driven). The
// driven rotations sit on the FK controls' own nodes: the control stays at zero, its shape
// follows the posed finger, and the animator's channels add to the driven pose as an offset
// in the control's frame. Several driven rotations on one node compose in the order Y, X, Z
// (spread and lean, then twist, then the bends), the controls' rotation order ZXY.
// The cup rotation pivots at the wrist, so it sits on an MCH node (L_ringCup_mch) above the
// finger's first control.
#include "core/rig/modules/hand/hand_module.h"

#include "core/base/names.h"
#include "core/rig/build_rig.h"
#include "core/rig/modules/chain/chain_module.h"
#include "core/rig/rig_builder.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

bool has_word(const std::string& name, const std::string& word) { return name.find(word) != std::string::npos; }

struct Finger {
    std::vector<int> joints;   // skeleton joints with a bone (controls), base to last
    std::vector<int> controls; // FK control per joint
    int tip = -1;              // the tip joint (no control), or -1
    bool thumb = false;
    float spread1 = 0.0f, spread2 = 0.0f;  // signed fan weights at joints 1 and 2 (-1..1)
    float lean = 1.0f;         // +1 / -1: the sign of a Y rotation leaning towards the thumb
    float cup = 0.0f;          // 0..1
    float relax = 0.0f;        // 0..1
    float thumb_spread = 1.0f; // sign away from the index (thumb only)
};

// Full poses (degrees) per joint of a finger, at the attribute's +90 and -90.
struct Bend {
    float full[3];
    float back[3];
    float bias[3];
};
constexpr Bend kCurl{{80, 100, 70}, {-30, -10, -10}, {-0.3f, 0.1f, 0.3f}};
constexpr Bend kScrunch{{-35, 85, 50}, {20, -15, -15}, {0, 0, 0}};
constexpr Bend kRelax{{30, 45, 35}, {-10, -10, -10}, {0, 0, 0}};
constexpr Bend kThumbCurl{{15, 45, 70}, {-10, -15, -20}, {-0.2f, 0.1f, 0.3f}};
constexpr Bend kThumbScrunch{{-25, 45, 45}, {15, -15, -15}, {0, 0, 0}};
constexpr float kSpread = 25.0f, kMidSpread = 15.0f, kThumbSpread = 35.0f;
constexpr float kCup = 35.0f, kTwist = 30.0f, kLean = 30.0f;

struct HandBuild {
    RigBuilder& b;
    ModuleContext& ctx;
    const std::string& module;
    const std::string& type;
    Side side = Side::Left;
    std::vector<Finger> fingers{};  // the thumb first (if any), then index .. pinky
    int wrist_node = -1;
    int settings = -1;
    int curl = -1, scrunch = -1, relax = -1, cup = -1, spread = -1, mid_spread = -1;
    int thumb_curl = -1, thumb_scrunch = -1, thumb_spread = -1, twist = -1, lean = -1;

    const Joint& J(int j) const { return ctx.skeleton.joints[j]; }
    glm::vec3 P(int j) const { return J(j).position(); }
    glm::vec3 axis(int j, int k) const { return glm::normalize(glm::vec3(J(j).rest[k])); }
    // The bone's direction from joint j to the next joint of its finger.
    glm::vec3 bone(const Finger& f, size_t k) const {
        const int next = k + 1 < f.joints.size() ? f.joints[k + 1] : f.tip;
        return next >= 0 ? glm::normalize(P(next) - P(f.joints[k])) : glm::vec3(J(f.joints[k]).rest[0]);
    }
    // Where a positive rotation of joint k about its local axis `a` moves the finger's tip.
    glm::vec3 motion(const Finger& f, size_t k, int a) const { return glm::cross(axis(f.joints[k], a), bone(f, k)); }

    // ---- stage 1: the fingers and their geometry --------------------------------------------
    bool find_fingers() {
        const std::vector<int> joints = ctx.joints_of(module);
        for (int j : joints) {
            const int p = J(j).parent;
            if (p >= 0 && J(p).module == module) continue;  // not a finger's base
            Finger f;
            for (int k = j; k >= 0;) {
                if (!J(k).deform) {
                    f.tip = k;
                    break;
                }
                f.joints.push_back(k);
                int child = -1;
                for (int c : joints)
                    if (J(c).parent == k) {
                        child = c;
                        break;
                    }
                k = child;
            }
            if (f.joints.empty()) continue;
            f.thumb = has_word(J(j).name, "thumb");
            fingers.push_back(f);
        }
        if (fingers.empty()) return false;
        side = J(fingers[0].joints[0]).side;
        wrist_node = ctx.parent_node(fingers[0].joints[0]);
        // The thumb first, then the fingers by their distance from it (index .. pinky).
        std::stable_sort(fingers.begin(), fingers.end(), [](const Finger& a, const Finger& b) { return a.thumb && !b.thumb; });
        const auto thumb = std::find_if(fingers.begin(), fingers.end(), [](const Finger& f) { return f.thumb; });
        if (thumb != fingers.end()) {
            const glm::vec3 t = P(thumb->joints[0]);
            std::stable_sort(fingers.begin() + 1, fingers.end(), [&](const Finger& a, const Finger& b) {
                return glm::length(P(a.joints[0]) - t) < glm::length(P(b.joints[0]) - t);
            });
        }
        return true;
    }

    // Weights and signs from the hand's shape, so both hands (mirror images) get mirror-image
    // motion from the same numbers.
    void measure() {
        std::vector<Finger*> hand;
        for (Finger& f : fingers)
            if (!f.thumb) hand.push_back(&f);
        if (hand.empty()) return;
        glm::vec3 centre(0.0f);
        for (Finger* f : hand) centre += P(f->joints[0]);
        centre /= float(hand.size());
        const Finger* thumb = fingers[0].thumb ? &fingers[0] : nullptr;
        float widest1 = 0.0f, widest2 = 0.0f;
        for (Finger* f : hand) {
            const glm::vec3 out = P(f->joints[0]) - centre;  // away from the hand's centre line
            f->spread1 = glm::dot(glm::normalize(motion(*f, 0, 1)), out);
            widest1 = std::max(widest1, std::abs(f->spread1));
            if (f->joints.size() > 1) {
                f->spread2 = glm::dot(glm::normalize(motion(*f, 1, 1)), out);
                widest2 = std::max(widest2, std::abs(f->spread2));
            }
            if (thumb) f->lean = glm::dot(motion(*f, 0, 1), P(thumb->joints[0]) - centre) >= 0.0f ? 1.0f : -1.0f;
        }
        for (Finger* f : hand) {
            f->spread1 = widest1 > 0.0f ? f->spread1 / widest1 : 0.0f;
            f->spread2 = widest2 > 0.0f ? f->spread2 / widest2 : 0.0f;
        }
        const int n = int(hand.size());
        for (int r = 0; r < n; ++r) {
            hand[r]->relax = float(r + 1) / float(n);
            hand[r]->cup = n >= 3 ? std::clamp(float(r - 1) / float(n - 2), 0.0f, 1.0f) : 0.0f;
        }
        if (thumb) {
            Finger& t = fingers[0];
            const glm::vec3 away = P(t.joints[0]) - P(hand[0]->joints[0]);
            t.thumb_spread = glm::dot(motion(t, 0, 1), away) >= 0.0f ? 1.0f : -1.0f;
        }
    }

    // ---- stage 2: the settings gear ---------------------------------------------------------
    // The arm's FK control on the wrist, for pick-walking up from the hand (-1 if none).
    int wrist_control() const {
        const int wrist = J(fingers[0].joints[0]).parent;
        if (wrist < 0) return -1;
        const Rig& rig = b.rig();
        for (size_t c = 0; c < rig.controls.size(); ++c) {
            const RigControl& rc = rig.controls[c];
            if (rc.module == J(wrist).module && rc.kind == "fk" &&
                glm::length(glm::vec3(rig.nodes[rc.node].rest[3]) - P(wrist)) < 1e-6f * ctx.height)
                return int(c);
        }
        return -1;
    }

    // Over the back of the hand, half way from the wrist to the knuckles, riding the wrist.
    void make_settings() {
        glm::vec3 knuckles(0.0f), palm(0.0f);
        for (const Finger& f : fingers) {
            knuckles += P(f.joints[0]);
            if (!f.thumb) palm += glm::cross(axis(f.joints[0], 2), bone(f, 0));  // where curling goes
        }
        knuckles /= float(fingers.size());
        const glm::mat4 wrist = b.rig().nodes[wrist_node].rest;
        const glm::vec3 w(wrist[3]);
        const glm::vec3 back = glm::length(palm) > 0.0f ? -glm::normalize(palm) : glm::vec3(0, 1, 0);
        ControlSpec s;
        s.name = make_name(side, "hand", NodeKind::Control);
        s.kind = "switch";
        s.shape = ControlShape::Gear;
        s.size = ctx.size(0.02f);
        s.rotate = false;
        s.pick_parent = wrist_control();
        const glm::vec3 at = glm::mix(w, knuckles, 0.5f) + back * ctx.size(0.04f);
        settings = b.add_control(module, side, wrist_node, frame_at(wrist, at), s);
        b.fk(b.node_of_control(settings));
        auto degrees = [&](const char* name) { return b.add_attribute(settings, name, AttributeUnit::Degrees, -180, 180, 0); };
        curl = degrees("curl");
        scrunch = degrees("scrunch");
        relax = degrees("relax");
        cup = degrees("cup");
        spread = degrees("spread");
        mid_spread = degrees("midSpread");
        thumb_curl = degrees("thumbCurl");
        thumb_scrunch = degrees("thumbScrunch");
        thumb_spread = degrees("thumbSpread");
        twist = degrees("twist");
        lean = degrees("lean");
    }

    // ---- stage 3: controls and their driven keys -------------------------------------------
    void drive(int node, int attribute, int axis_index, float full, float back, float bias = 0.0f) {
        if (full == 0.0f && back == 0.0f) return;
        const DrivenKey keys[3] = {{-90.0f, back}, {0.0f, 0.0f}, {90.0f, full}};
        b.add_step(DrivenStep{node, attribute, axis_index, make_driven_curve(keys, bias)});
    }
    void drive_bend(int node, int attribute, const Bend& bend, size_t k, float weight = 1.0f) {
        const size_t i = std::min<size_t>(k, 2);
        drive(node, attribute, 2, weight * bend.full[i], weight * bend.back[i], bend.bias[i]);
    }

    // The cup pivot of a finger: at the wrist, its X along the hand's length turned so that a
    // positive rotation carries the finger's knuckle towards the palm.
    int make_cup(const Finger& f, int parent) {
        const glm::mat4 wrist = b.rig().nodes[wrist_node].rest;
        const glm::vec3 w(wrist[3]);
        glm::vec3 length(0.0f);
        for (const Finger& g : fingers)
            if (!g.thumb) length += P(g.joints[0]) - w;
        length = glm::normalize(length);
        const glm::vec3 palm = glm::normalize(glm::cross(axis(f.joints[0], 2), bone(f, 0)));
        glm::vec3 out = P(f.joints[0]) - w;
        out -= length * glm::dot(out, length);  // the knuckle's offset across the hand
        glm::vec3 a = glm::cross(out, palm);   // a x out points to the palm
        if (glm::length(a) < 1e-9f) a = length;
        const auto parts = parse_name(J(f.joints[0]).name);
        const std::string name = std::string(side_name(side)) + "_" + (parts ? parts->part : "finger") + "Cup_mch";
        const int node = b.add_node(name, parent, Layer::Mch, aim_frame(w, a, palm));
        drive(node, cup, 0, kCup * f.cup, -0.3f * kCup * f.cup);
        b.fk(node);
        return node;
    }

    void make_finger(Finger& f) {
        int parent = wrist_node;
        if (f.cup > 0.0f) parent = make_cup(f, parent);
        int pick = settings;
        for (size_t k = 0; k < f.joints.size(); ++k) {
            const Joint& joint = J(f.joints[k]);
            ControlSpec s = fk_spec(with_kind(joint.name, NodeKind::Control), ctx.size(0.012f), pick);
            s.order = RotateOrder::ZXY;  // spread (Y) last, twist (X) in the middle, curl (Z) first
            const int c = b.add_control(module, side, parent, joint.rest, s);
            const int node = b.node_of_control(c);
            // Y: spread, lean; X: twist; Z: the bends (see the file comment for the order).
            if (f.thumb) {
                if (k == 0) drive(node, thumb_spread, 1, kThumbSpread * f.thumb_spread, -0.4f * kThumbSpread * f.thumb_spread);
                drive_bend(node, thumb_curl, kThumbCurl, k);
                drive_bend(node, thumb_scrunch, kThumbScrunch, k);
            } else {
                if (k == 0) {
                    drive(node, spread, 1, kSpread * f.spread1, -0.4f * kSpread * f.spread1);
                    drive(node, lean, 1, kLean * f.lean, -kLean * f.lean);
                    drive(node, twist, 0, kTwist, -kTwist);
                }
                if (k == 1) drive(node, mid_spread, 1, kMidSpread * f.spread2, -0.4f * kMidSpread * f.spread2);
                drive_bend(node, curl, kCurl, k);
                drive_bend(node, scrunch, kScrunch, k);
                drive_bend(node, relax, kRelax, k, f.relax);
            }
            b.fk(node);
            f.controls.push_back(c);
            add_deform_follow(b, ctx, f.joints[k], node);
            parent = node;
            pick = c;
        }
        if (f.tip >= 0) {
            const int tip = b.add_node(J(f.tip).name, ctx.parent_node(f.tip), Layer::Def, J(f.tip).rest);
            b.fk(tip);
            ctx.joint_node[f.tip] = tip;
        }
    }

    // Joints off the finger chains (a branch an added part brought): plain FK, tips follow.
    void make_others() {
        for (int j : ctx.joints_of(module)) {
            if (ctx.joint_node[j] >= 0) continue;
            const Joint& joint = J(j);
            int source = ctx.parent_node(j);
            if (joint.deform) {
                const int c = b.add_control(module, side, source, joint.rest,
                                            fk_spec(with_kind(joint.name, NodeKind::Control), ctx.size(0.012f), settings));
                source = b.node_of_control(c);
                b.fk(source);
                add_deform_follow(b, ctx, j, source);
            } else {
                const int node = b.add_node(joint.name, source, Layer::Def, joint.rest);
                b.fk(node);
                ctx.joint_node[j] = node;
            }
        }
    }

    void build() {
        b.begin_module(module, type, side);
        measure();
        make_settings();
        for (Finger& f : fingers) make_finger(f);
        make_others();
    }
};

void build_hand_module(RigBuilder& b, ModuleContext& ctx, const std::string& module, const std::string& type) {
    HandBuild hand{b, ctx, module, type};
    if (!hand.find_fingers()) return build_chain_module(b, ctx, module, type);
    hand.build();
}

}  // namespace

void register_hand_module(ModuleRegistry& registry) {
    ModuleType t;
    t.name = "hand";
    t.traits.limb_like = true;
    t.traits.pole_direction = {0, 1, 0};  // knuckles point up in the T-pose
    t.traits.curls_as_whole = true;       // each finger is checked first bone against last
    t.traits.picker = PickerPlacement::HandInset;
    t.traits.step_kinds = step_bit<FkStep>() | step_bit<DrivenStep>() | step_bit<FollowStep>();
    t.build = build_hand_module;
    registry.add(t);
}

}  // namespace rs
