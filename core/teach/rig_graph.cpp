// The rig graph: the steps' reads and writes, followed in program order.
#include "core/teach/rig_graph.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace rs {

namespace {

// Nodes a custom step writes: it runs once after the steps before it, and an entry whose bits
// changed was written; an entry whose bits did not change is set to NaN and the step run again
// on that copy: written if it is no longer NaN.
std::vector<int> custom_writes(const Rig& rig, size_t step) {
    const RigPose pose = rest_pose(rig);
    RigState state;
    state.resize(rig);
    evaluate_steps(rig, pose, state, 0, step);
    const std::vector<glm::mat4> before = state.world;
    const RigState ready = state;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    evaluate_steps(rig, pose, state, step, step + 1);
    std::vector<int> out;
    for (size_t n = 0; n < rig.nodes.size(); ++n) {
        if (std::memcmp(&before[n], &state.world[n], sizeof(glm::mat4)) != 0) {
            out.push_back(int(n));
            continue;
        }
        // Unchanged bits: written with the same value? Poison it and run again.
        RigState probe = ready;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) probe.world[n][c][r] = nan;
        evaluate_steps(rig, pose, probe, step, step + 1);
        if (!std::isnan(probe.world[n][3][0])) out.push_back(int(n));
    }
    return out;
}

// What one node a step writes depends on, as the evaluation reads it. With a pose (and its
// evaluated state) only the reads that matter under it are kept; without, all of them.
struct Dependency {
    int node = -1;            // written
    std::vector<int> reads;   // nodes whose world matrices it uses
    bool own_channels = false;  // it applies its own control's channels (FK, space switch)
    int pivot = -1;           // a pivot control whose translation it applies (FK with a pivot)
};

float attribute_value(const RigPose* pose, int a, float fallback) {
    return pose && a >= 0 ? pose->attributes[size_t(a)] : fallback;
}

std::vector<int> fixed_writes(const RigStep& step);

std::vector<Dependency> step_dependencies(const Rig& rig, const RigStep& step, const std::vector<int>& writes,
                                          const RigPose* pose, const RigState* state, const EvaluateOptions& o) {
    std::vector<Dependency> out;
    auto one = [&](int node, std::vector<int> reads) {
        Dependency d;
        d.node = node;
        d.reads = std::move(reads);
        out.push_back(std::move(d));
        return &out.back();
    };
    auto parent = [&](int node) {
        const int p = rig.nodes[size_t(node)].parent;
        return p >= 0 ? std::vector<int>{p} : std::vector<int>{};
    };
    if (const auto* s = std::get_if<FkStep>(&step)) {
        Dependency* d = one(s->node, parent(s->node));
        d->own_channels = true;
        if (s->pivot >= 0) {
            // T(t + p) R T(-p) moves the node by p - R p: nothing while it does not turn.
            bool turns = true;
            if (pose && state) {
                const int c = rig.nodes[size_t(s->node)].control;
                turns = state->driven[size_t(s->node)] != glm::vec3(0.0f) ||
                        (c >= 0 && pose->channels[size_t(c)].rotate != glm::vec3(0.0f));
            }
            if (turns) d->pivot = s->pivot;
        }
    } else if (const auto* s = std::get_if<TwoBoneIkStep>(&step)) {
        // The bones bend towards the pole (or the default plane, from the parent); the end sits
        // on the target (or short of it on the root-target line) with the target's rotation.
        std::vector<int> bones = parent(s->upper);
        bones.push_back(s->target);
        if (o.pole) bones.push_back(s->pole);
        one(s->upper, bones);
        one(s->lower, bones);
        // Within reach the end's position is the target's (the double-precision solve rounds to
        // the target's floats), so it no longer depends on the root: a small move of the root
        // leaves a planted foot where it is; only at full extension does it drag the end along.
        std::vector<int> end = {s->target};
        bool reached = false;
        if (pose && state) {
            const TwoBoneIkInput in = two_bone_ik_input(rig, *pose, *state, *s, o);
            const float x = glm::distance(in.target, in.root);
            const float a = glm::distance(in.mid, in.root), b = glm::distance(in.end, in.mid);
            const float reach = in.stretch && x > a + b ? x : a + b;
            reached = (x < (1.0f - 1e-5f) * reach && x > (1.0f + 1e-5f) * std::fabs(a - b)) || in.lock >= 1.0f;
        }
        if (!reached) end.push_back(parent(s->upper).empty() ? s->target : parent(s->upper)[0]);
        // A hind leg's hock spring turns the target about its pivot by the fold at the stifle,
        // which the root's distance sets.
        if (s->spring >= 0 && attribute_value(pose, s->spring, 100.0f) > 0.0f) {
            end.push_back(s->spring_pivot);
            if (!parent(s->upper).empty()) end.push_back(parent(s->upper)[0]);
        }
        one(s->end, end);
    } else if (const auto* s = std::get_if<BlendStep>(&step)) {
        const float w = std::clamp(attribute_value(pose, s->attribute, 50.0f) / 100.0f, 0.0f, 1.0f);
        std::vector<int> reads;
        if (w < 1.0f) reads.push_back(s->a);
        if (w > 0.0f) reads.push_back(s->b);
        one(s->out, reads);
    } else if (const auto* s = std::get_if<FollowStep>(&step)) {
        one(s->node, {s->source});
    } else if (const auto* s = std::get_if<TwistStep>(&step)) {
        one(s->node, {s->from, s->to});
    } else if (const auto* s = std::get_if<SpaceStep>(&step)) {
        std::vector<int> reads;
        const float value = attribute_value(pose, s->attribute, 0.0f);
        if (!pose) {
            for (int k = 0; k < s->count; ++k) reads.push_back(s->targets[size_t(k)]);
        } else if (s->blend) {
            const float w = std::clamp(value / 100.0f, 0.0f, 1.0f);
            if (w < 1.0f) reads.push_back(s->targets[0]);
            if (w > 0.0f) reads.push_back(s->targets[1]);
        } else {
            reads.push_back(s->targets[size_t(std::clamp(int(std::lround(value)), 0, s->count - 1))]);
        }
        if (s->orient_only) reads.push_back(s->targets[0]);
        one(s->node, reads)->own_channels = true;
    } else if (const auto* s = std::get_if<SplineIkStep>(&step)) {
        if (!o.spline) {  // rigid on the start
            for (int i = 0; i < s->count; ++i) one(s->joints[size_t(i)], {s->start});
        } else {
            // The last joint takes the end control's rotation and, stretching, sits on it.
            const bool stretch = o.stretch && attribute_value(pose, s->stretch, 1.0f) > 0.5f;
            for (int i = 0; i + 1 < s->count; ++i) one(s->joints[size_t(i)], {s->start, s->end});
            if (s->count > 0) one(s->joints[size_t(s->count - 1)], stretch && pose ? std::vector<int>{s->end} : std::vector<int>{s->start, s->end});
        }
    } else if (const auto* s = std::get_if<CustomStep>(&step)) {
        // A module's own mechanism: every integer parameter that names a node may be read
        // (some are counts or attributes; reading too much only widens the path).
        std::vector<int> reads;
        for (int v : step_ints(rig, *s))
            if (v >= 0 && size_t(v) < rig.nodes.size()) reads.push_back(v);
        for (int w : writes) one(w, reads);
    }
    return out;
}

std::vector<int> fixed_writes(const RigStep& step) {
    if (const auto* s = std::get_if<FkStep>(&step)) return {s->node};
    if (const auto* s = std::get_if<TwoBoneIkStep>(&step)) return {s->upper, s->lower, s->end};
    if (const auto* s = std::get_if<BlendStep>(&step)) return {s->out};
    if (const auto* s = std::get_if<FollowStep>(&step)) return {s->node};
    if (const auto* s = std::get_if<TwistStep>(&step)) return {s->node};
    if (const auto* s = std::get_if<SpaceStep>(&step)) return {s->node};
    if (const auto* s = std::get_if<SplineIkStep>(&step)) return std::vector<int>(s->joints.begin(), s->joints.begin() + s->count);
    return {};  // DrivenStep writes only the driven scratch of its node
}

const char* step_kind(const RigStep& step) {
    static const char* kNames[] = {"FK", "driven key", "two-bone IK", "IK/FK blend", "follow", "twist", "space switch",
                                   "spline IK", "custom step"};
    return kNames[step.index()];
}

}  // namespace

std::vector<std::vector<int>> step_writes(const Rig& rig) {
    std::vector<std::vector<int>> out(rig.steps.size());
    for (size_t i = 0; i < rig.steps.size(); ++i)
        out[i] = std::holds_alternative<CustomStep>(rig.steps[i]) ? custom_writes(rig, i) : fixed_writes(rig.steps[i]);
    return out;
}

RigGraph build_rig_graph(const Rig& rig) {
    RigGraph g;
    const size_t n = rig.nodes.size();
    g.writer.assign(n, -1);
    g.inputs.assign(n, {});
    const auto writes = step_writes(rig);
    for (size_t i = 0; i < rig.steps.size(); ++i) {
        for (const Dependency& d : step_dependencies(rig, rig.steps[i], writes[i], nullptr, nullptr, EvaluateOptions{})) {
            if (g.writer[size_t(d.node)] < 0) {
                g.writer[size_t(d.node)] = int(i);
                g.order.push_back(d.node);
            }
            g.inputs[size_t(d.node)] = d.reads;  // the last write is the value the rig ends with
        }
    }
    for (size_t v = 0; v < n; ++v)
        if (g.writer[v] < 0) g.order.push_back(int(v));  // never written: keeps its rest (none in a built rig)
    for (int v : g.order) g.by_layer[size_t(rig.nodes[size_t(v)].layer)].push_back(v);
    return g;
}

std::string node_description(const Rig& rig, const RigGraph& graph, int node) {
    const RigNode& rn = rig.nodes[size_t(node)];
    std::string s = std::string(layer_name(rn.layer)) + " " + rn.name + ": ";
    const int step = graph.writer[size_t(node)];
    if (step < 0) return s + "kept at its rest transform";
    const RigStep& st = rig.steps[size_t(step)];
    s += step_kind(st);
    if (const auto* b = std::get_if<BlendStep>(&st))
        s += " of " + rig.nodes[size_t(b->a)].name + " and " + rig.nodes[size_t(b->b)].name + " by " +
             rig.attributes[size_t(b->attribute)].name;
    else if (const auto* ik = std::get_if<TwoBoneIkStep>(&st))
        s += std::string(node == ik->upper ? ", upper bone" : node == ik->lower ? ", lower bone" : ", end") + " reaching " +
             rig.nodes[size_t(ik->target)].name + ", bending towards " + rig.nodes[size_t(ik->pole)].name;
    else if (rn.control >= 0)
        s += ", moved by " + rig.controls[size_t(rn.control)].name;
    else if (!graph.inputs[size_t(node)].empty())
        s += " from " + rig.nodes[size_t(graph.inputs[size_t(node)].front())].name;
    return s;
}

ControlPath control_path(const Rig& rig, const RigPose& pose, const RigState& state, int control,
                         const EvaluateOptions& options) {
    ControlPath path;
    if (control < 0 || size_t(control) >= rig.controls.size()) return path;
    const RigControl& c = rig.controls[size_t(control)];
    if (!c.translate && !c.rotate) return path;
    std::vector<char> moved(rig.nodes.size(), 0);
    std::vector<int> first_moved(rig.nodes.size(), -1);
    const auto writes = step_writes(rig);
    for (size_t i = 0; i < rig.steps.size(); ++i) {
        if (writes[i].empty()) continue;
        const std::vector<Dependency> deps = step_dependencies(rig, rig.steps[i], writes[i], &pose, &state, options);
        std::vector<char> now(deps.size(), 0);  // all of the step's reads first, then its writes
        for (size_t k = 0; k < deps.size(); ++k) {
            const Dependency& d = deps[k];
            bool m = d.pivot == control || (d.own_channels && rig.nodes[size_t(d.node)].control == control);
            for (int v : d.reads) m = m || moved[size_t(v)];
            now[k] = m ? 1 : 0;
        }
        for (size_t k = 0; k < deps.size(); ++k) {
            const int w = deps[k].node;
            moved[size_t(w)] = now[k];  // a later write replaces the value
            if (now[k] && first_moved[size_t(w)] < 0) first_moved[size_t(w)] = int(i);
        }
    }
    std::vector<std::pair<int, int>> by_step;
    for (size_t v = 0; v < rig.nodes.size(); ++v)
        if (moved[v]) by_step.emplace_back(first_moved[v], int(v));
    std::sort(by_step.begin(), by_step.end());
    for (const auto& [step, v] : by_step) path.nodes.push_back(v);
    for (size_t j = 0; j < rig.deform_nodes.size(); ++j)
        if (moved[size_t(rig.deform_nodes[j])]) path.deform_joints.push_back(int(j));
    return path;
}

}  // namespace rs
