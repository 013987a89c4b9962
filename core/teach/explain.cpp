// Which mechanisms a control takes part in, and the sentences that say how, in the paper's
// terms. The numbers come from mechanism_readout; the words depend only on the control's kind
// and on the mechanisms found.
#include "core/teach/explain.h"

#include <algorithm>
#include <cstdio>

namespace rs {

namespace {

bool owns_attribute(const RigControl& c, int attribute) {
    return attribute >= 0 && std::find(c.attributes.begin(), c.attributes.end(), attribute) != c.attributes.end();
}

const RigModule* module_of(const Rig& rig, int control) {
    for (const RigModule& m : rig.modules)
        if (std::find(m.controls.begin(), m.controls.end(), control) != m.controls.end()) return &m;
    return nullptr;
}

bool is_leg(const RigModule* m) { return m && (m->type == "leg" || m->type == "frontLeg" || m->type == "hindLeg"); }

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), fmt, a, b, c);
    return buf;
}

// The first sentence: what this kind of control is for.
std::string purpose(const RigControl& c, const RigModule* m, const Explanation& e) {
    const std::string hinge = is_leg(m) ? "knee" : "elbow";
    const std::string limb = m ? m->type : "limb";
    if (c.kind == "ik" && !e.two_bone.empty())
        return "Inverse kinematics (IK): the " + limb + "'s end follows this control, and a rotate-plane solver finds the " + hinge +
               " from the bone lengths A and B and the distance X to the target by the law of cosines; past the chain's length "
               "C = A + B the stretch option scales both bones by X / C.";
    if (c.kind == "pole")
        return "Pole vector: the " + hinge + " stays in the plane through the limb's root, its IK target and this control, on "
               "this control's side, so moving it swings the limb about the root-target line without changing its reach; the " +
               hinge + " lock pulls the joint onto it.";
    if (c.kind == "hips" || c.kind == "chest" || (!e.splines.empty() && c.kind != "switch" && c.kind != "head"))
        return "Spline IK: the chain's joints are spread by arc length along a Bezier curve between its two end controls, "
               "this one shaping its " + std::string(c.kind == "chest" ? "end" : "start") +
               "; with stretch each joint scales by S = C / C0, the curve's length over its rest length.";
    if (c.kind == "switch" && !e.two_bone.empty())
        return "The " + limb + "'s settings: ikFk is the IK/FK blend of every deform joint between the FK chain (0) and the IK "
               "chain (100), stretch lets the IK chain grow past its length C, the " + hinge +
               " lock chooses the pole over the stretch, and fkOrient is a space switch for the FK chain's top.";
    if (c.kind == "switch" && !e.splines.empty())
        return "The " + limb + "'s settings: ikFk blends its deform joints between the spline IK chain (0) and the FK "
               "controls (100), and stretch lets the spline scale its joints by S = C / C0.";
    if (!e.driven.empty())
        return "Driven keys (set driven key): each attribute of this control turns its joints through a key curve, input in "
               "degrees against the joint's rotation, so one number poses a whole chain.";
    if (c.kind == "head")
        return "The head turns by forward kinematics at the end of the neck's spline IK; its headSpace is a space switch that "
               "keeps the orientation of the chest, the body or the world.";
    if (c.kind == "root" || c.kind == "body")
        return "The " + c.kind + " control carries everything below it by forward kinematics (FK): the whole character "
               "moves with it.";
    if (c.kind == "pivot") return "The body's pivot: the point the body control rotates about (it moves no joint by itself).";
    if (!e.blends.empty() && e.blends.front().ik_fk)
        return "Forward kinematics (FK): this control turns its joint directly and the joints below follow; the IK/FK blend "
               "weight says how much of the FK chain reaches the deform joints.";
    return "Forward kinematics (FK): this control turns its joint directly, and the joints below follow.";
}

// A second sentence for a mechanism the first did not name.
std::string aside(const RigControl& c, const Explanation& e) {
    if (c.kind == "ik" && !e.driven.empty())
        return " Its foot roll attributes drive the reverse foot's pivots by driven keys: the heel, the ball, then the toe tip "
               "past the toe break.";
    for (const BlendReadout& b : e.blends)
        if (!b.ik_fk && c.kind != "head" && c.kind != "switch")
            return " A space switch chooses which parent it follows.";
    return "";
}

}  // namespace

Explanation explain_control(const Rig& rig, const RigPose& pose, const RigState& state, int control,
                            const EvaluateOptions& options) {
    Explanation e;
    if (control < 0 || size_t(control) >= rig.controls.size()) return e;
    e.control = control;
    const RigControl& c = rig.controls[size_t(control)];
    const RigModule* m = module_of(rig, control);
    const int node = c.node, parent = node >= 0 ? rig.nodes[size_t(node)].parent : -1;
    const bool limb_control = m && m->has_ik() &&
                              (control == m->limb.ik_control || control == m->limb.pole_control || control == m->limb.settings_control);
    const bool in_module_range = m != nullptr;
    for (size_t i = 0; i < rig.steps.size(); ++i) {
        const int step = int(i);
        const bool own_module = in_module_range && step >= m->first_step && step < m->first_step + m->step_count;
        const RigStep& s = rig.steps[i];
        if (const auto* ik = std::get_if<TwoBoneIkStep>(&s)) {
            if ((own_module && limb_control) || ik->pole == node || owns_attribute(c, ik->stretch) || owns_attribute(c, ik->lock))
                e.two_bone.push_back(read_two_bone_ik(rig, pose, state, step, options));
        } else if (const auto* sp = std::get_if<SplineIkStep>(&s)) {
            // Its ends follow the end controls (as children) or are them.
            const auto end_of = [&](int n) { return n == node || rig.nodes[size_t(n)].parent == node; };
            if (end_of(sp->start) || end_of(sp->end) || owns_attribute(c, sp->stretch) || owns_attribute(c, sp->twist) ||
                (own_module && c.kind == "switch"))
                e.splines.push_back(read_spline_ik(rig, pose, state, step, options));
        } else if (const auto* d = std::get_if<DrivenStep>(&s)) {
            if (owns_attribute(c, d->attribute)) e.driven.push_back(read_driven(rig, pose, step, options));
        } else if (const auto* b = std::get_if<BlendStep>(&s)) {
            const bool fk_side = b->a == node || b->b == node;
            if (owns_attribute(c, b->attribute) || fk_side || (own_module && limb_control && c.kind != "pole"))
                e.blends.push_back(read_blend(rig, pose, state, step));
        } else if (const auto* sw = std::get_if<SpaceStep>(&s)) {
            if (owns_attribute(c, sw->attribute) || sw->node == node || (parent >= 0 && sw->node == parent))
                e.blends.push_back(read_blend(rig, pose, state, step));
        }
    }
    e.title = c.name + ": " + (m ? m->name + " " : std::string()) + c.kind + " control";
    e.text = purpose(c, m, e) + aside(c, e);
    return e;
}

std::vector<std::string> explanation_lines(const Rig& rig, const Explanation& e) {
    std::vector<std::string> lines;
    for (const TwoBoneIkReadout& r : e.two_bone) {
        lines.push_back(format("two-bone IK: A %.3f m, B %.3f m, C = A + B %.3f m", r.a, r.b, r.c));
        lines.push_back(format(r.x <= r.c ? "X %.3f m <= C: stretch %.3f" : "X %.3f m > C: stretch %.3f", r.x, r.stretch) +
                        (r.stretch_on ? "" : " (no stretch)"));
        lines.push_back(format("pole vector %.3f m", glm::length(r.pole_vector)) + (r.pole_on ? "" : " (default plane)"));
        if (r.lock > 0.0f) lines.push_back(format("lock %.0f%%: pull %.3f m", 100.0 * r.lock, glm::length(r.lock_pull)));
    }
    for (const SplineIkReadout& r : e.splines) {
        lines.push_back(format("spline IK: arc C %.3f m, rest C0 %.3f m", r.arc_length, r.rest_length));
        lines.push_back(format("scale S = C / C0 %.3f", r.scale) + (r.stretch_on ? "" : " (no stretch)"));
        std::string t = "t:";
        for (float p : r.params) t += format(" %.2f", p);
        lines.push_back(t);
    }
    // Driven curves: each one of an attribute moved off its rest value; the ones at rest in one line.
    std::string at_rest;
    int resting = 0;
    for (const DrivenReadout& r : e.driven) {
        const RigAttribute& a = rig.attributes[size_t(r.attribute)];
        if (r.input != a.default_value) continue;
        if (at_rest.find(" " + a.name + ",") == std::string::npos) at_rest += " " + a.name + ",";
        ++resting;
    }
    for (const DrivenReadout& r : e.driven) {
        const std::string& attr = rig.attributes[size_t(r.attribute)].name;
        if (r.input == rig.attributes[size_t(r.attribute)].default_value) continue;
        const char* axis = r.axis == 0 ? "X" : r.axis == 1 ? "Y" : "Z";
        lines.push_back(attr + format(" %.1f -> ", r.input) + rig.nodes[size_t(r.node)].name + " " + axis +
                        format(" %.1f deg", r.output) + (r.muted ? " (off)" : ""));
    }
    if (resting > 0) {
        at_rest.pop_back();
        lines.push_back("driven keys at rest (" + std::to_string(resting) + " curves):" + at_rest);
    }
    bool blend_title = false;
    for (const BlendReadout& r : e.blends) {
        const std::string& node = rig.nodes[size_t(r.node)].name;
        if (r.ik_fk && !blend_title) {
            lines.push_back("IK/FK blend (" + rig.attributes[size_t(r.attribute)].name + "):");
            blend_title = true;
        }
        if (r.ik_fk)
            lines.push_back(node + format(": %.0f%% ", 100.0 * r.weight) + rig.nodes[size_t(r.candidates[1])].name +
                            format(", %.0f%% ", 100.0 * (1.0 - r.weight)) + rig.nodes[size_t(r.candidates[0])].name);
        else if (r.choice) lines.push_back(node + ": space " + rig.nodes[size_t(r.candidates[size_t(r.weight)])].name);
        else lines.push_back(node + format(": space blend %.0f%%", 100.0 * r.weight));
    }
    return lines;
}

}  // namespace rs
