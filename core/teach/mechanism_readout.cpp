// Reading the mechanisms' numbers back: each readout rebuilds its solver's inputs with the
// evaluation's own functions and solves again, which gives the same bits as the evaluation did.
#include "core/teach/mechanism_readout.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

bool is_muted(const EvaluateOptions& o, int attribute) {
    return attribute >= 0 && size_t(attribute) < o.muted_attributes.size() && o.muted_attributes[size_t(attribute)] != 0;
}

}  // namespace

TwoBoneIkReadout read_two_bone_ik(const Rig& rig, const RigPose& pose, const RigState& state, int step,
                                  const EvaluateOptions& options) {
    const auto& st = std::get<TwoBoneIkStep>(rig.steps[size_t(step)]);
    const TwoBoneIkInput in = two_bone_ik_input(rig, pose, state, st, options);
    const TwoBoneIkOutput out = solve_two_bone_ik(in);
    TwoBoneIkReadout r;
    r.step = step;
    r.upper = st.upper;
    r.lower = st.lower;
    r.end = st.end;
    r.root = in.root;
    r.mid = out.mid;
    r.end_position = out.end;
    r.target = in.target;
    r.pole = in.pole;
    r.a = glm::length(in.mid - in.root);
    r.b = glm::length(in.end - in.mid);
    r.c = r.a + r.b;
    r.x = glm::length(in.target - in.root);
    r.stretch_on = in.stretch;
    r.pole_on = options.pole;
    r.stretch = out.upper_scale;  // the solver's s: 1 while X <= C, X / C beyond (with no lock)
    r.lock = in.lock;
    r.reached = out.reached;
    // The pole plane through root, target and pole; the pole vector is the pole's offset from
    // the root-target line (the component that chooses the bend's side).
    const glm::vec3 u = r.x > 1e-12f ? (in.target - in.root) / r.x : glm::vec3(0.0f);
    r.pole_vector = (in.pole - in.root) - u * glm::dot(in.pole - in.root, u);
    const glm::vec3 n = glm::cross(in.target - in.root, in.pole - in.root);
    const float nl = glm::length(n);
    r.pole_normal = nl > 1e-12f ? n / nl : glm::vec3(0.0f);
    if (in.lock > 0.0f) {  // the lock's pull: where the mid went against where it would be unlocked
        TwoBoneIkInput free = in;
        free.lock = 0.0f;
        r.lock_pull = out.mid - solve_two_bone_ik(free).mid;
    }
    return r;
}

SplineIkReadout read_spline_ik(const Rig& rig, const RigPose& pose, const RigState& state, int step,
                               const EvaluateOptions& options) {
    const auto& st = std::get<SplineIkStep>(rig.steps[size_t(step)]);
    const SplineIkInput in = spline_ik_input(rig, pose, state, st, options);
    SplineIkReadout r;
    r.step = step;
    r.curve = in.curve;
    r.rest_length = st.rest_length;
    r.stretch_on = in.stretch;
    std::array<glm::vec3, 16> positions;
    std::array<float, 16> params;
    const SplineIkOutput out = solve_spline_ik(in, std::span<glm::vec3>(positions.data(), size_t(st.count)),
                                               std::span<float>(params.data(), size_t(st.count)));
    r.arc_length = out.curve_length;
    r.scale = out.stretch;
    for (int i = 0; i < out.joint_count; ++i) {
        r.joints.push_back(st.joints[size_t(i)]);
        r.params.push_back(params[size_t(i)]);
        r.positions.push_back(positions[size_t(i)]);
    }
    return r;
}

DrivenReadout read_driven(const Rig& rig, const RigPose& pose, int step, const EvaluateOptions& options, int sample_count) {
    const auto& st = std::get<DrivenStep>(rig.steps[size_t(step)]);
    DrivenReadout r;
    r.step = step;
    r.attribute = st.attribute;
    r.node = st.node;
    r.axis = st.axis;
    r.input = pose.attributes[size_t(st.attribute)];
    r.output = evaluate(st.curve, r.input);
    r.muted = is_muted(options, st.attribute);
    const RigAttribute& attr = rig.attributes[size_t(st.attribute)];
    const int n = std::max(sample_count, 2);
    for (int i = 0; i < n; ++i) {
        const float x = attr.min + (attr.max - attr.min) * float(i) / float(n - 1);
        r.samples.emplace_back(x, evaluate(st.curve, x));
    }
    return r;
}

BlendReadout read_blend(const Rig& rig, const RigPose& pose, const RigState& state, int step) {
    BlendReadout r;
    r.step = step;
    if (const auto* b = std::get_if<BlendStep>(&rig.steps[size_t(step)])) {
        r.node = b->out;
        r.candidates = {b->a, b->b, -1};
        r.candidate_world = {state.world[size_t(b->a)], state.world[size_t(b->b)], glm::mat4(1.0f)};
        r.attribute = b->attribute;
        r.weight = std::clamp((b->attribute >= 0 ? pose.attributes[size_t(b->attribute)] : 0.0f) / 100.0f, 0.0f, 1.0f);
        r.ik_fk = true;
        return r;
    }
    const auto& s = std::get<SpaceStep>(rig.steps[size_t(step)]);
    r.node = s.node;
    r.count = s.count;
    r.attribute = s.attribute;
    for (int k = 0; k < s.count; ++k) {
        r.candidates[size_t(k)] = s.targets[size_t(k)];
        glm::mat4 space = state.world[size_t(s.targets[size_t(k)])] * s.offsets[size_t(k)];
        if (s.orient_only) space[3] = (state.world[size_t(s.targets[0])] * s.offsets[0])[3];
        r.candidate_world[size_t(k)] = space;
    }
    const float value = s.attribute >= 0 ? pose.attributes[size_t(s.attribute)] : 0.0f;
    r.choice = !s.blend;
    r.weight = s.blend ? std::clamp(value / 100.0f, 0.0f, 1.0f) : float(std::clamp(int(std::lround(value)), 0, s.count - 1));
    return r;
}

}  // namespace rs
