// Keeping a clip's keys where one control drives one joint (see keep_keys.h).
#include "core/export/keep_keys.h"

#include "core/anim/sample_clip.h"
#include "core/rig/evaluate.h"
#include "core/skin/rig_skinning.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace rs {

namespace {

constexpr double kTranslationTolerance = 1e-6;  // of the character's height
constexpr double kRotationTolerance = 1e-6;     // radians
constexpr float kMaxLinearTurn = 90.0f;         // degrees per LINEAR rotation segment

// The exported joints' local transforms for a pose (one evaluation).
struct Evaluator {
    const Rig& rig;
    const ExportSkeleton& skeleton;
    RigState state;
    std::vector<glm::mat4> world;
    Evaluator(const Rig& r, const ExportSkeleton& s) : rig(r), skeleton(s), world(r.skeleton.joints.size()) { state.resize(r); }
    LocalPose operator()(const RigPose& pose) {
        evaluate(rig, pose, state);
        joint_worlds(rig, state, world);
        return local_pose(skeleton, world);
    }
};

double rotation_angle(const glm::dquat& a, const glm::dquat& b) {
    return 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b))));
}

// What moves each exported joint's local translation and rotation: the control channels
// (control * 6 + channel) and whether any attribute does.
struct Dependence {
    std::vector<std::set<int>> translation, rotation;
    std::vector<bool> attribute;
};

// Moves each control channel and each attribute of `at` in turn and marks the joints it moves.
void probe(Evaluator& eval, const RigPose& at, double height, Dependence& d) {
    const size_t n = eval.skeleton.joints.size();
    const LocalPose still = eval(at);
    const auto compare = [&](const LocalPose& moved, auto&& mark) {
        for (size_t e = 0; e < n; ++e) {
            const bool t = glm::distance(moved.local[e].translation, still.local[e].translation) > kTranslationTolerance * height;
            const bool r = rotation_angle(moved.local[e].rotation, still.local[e].rotation) > kRotationTolerance;
            if (t || r) mark(e, t, r);
        }
    };
    const Rig& rig = eval.rig;
    for (size_t c = 0; c < rig.controls.size(); ++c)
        for (int ch = 0; ch < kChannelCount; ++ch) {
            RigPose p = at;
            float& v = ch < 3 ? p.channels[c].translate[ch] : p.channels[c].rotate[ch - 3];
            v += ch < 3 ? float(0.05 * height) : 25.0f;
            const int id = int(c) * kChannelCount + ch;
            compare(eval(p), [&](size_t e, bool t, bool r) {
                if (t) d.translation[e].insert(id);
                if (r) d.rotation[e].insert(id);
            });
        }
    for (size_t a = 0; a < rig.attributes.size(); ++a) {
        RigPose p = at;
        const RigAttribute& attr = rig.attributes[a];
        const float step = std::max(1.0f, 0.25f * (attr.max - attr.min));
        float& v = p.attributes[a];
        v = v + step <= attr.max ? v + step : v - step;
        compare(eval(p), [&](size_t e, bool, bool) { d.attribute[e] = true; });
    }
}

// A pose away from rest where the rig's mechanisms show: every control channel moved by its own
// amount and every blend and angle attribute a third of the way along its range. At rest an IK
// chain lies on its FK chain, so moving an IK/FK blend there moves nothing.
RigPose generic_pose(const Rig& rig, const RigPose& base, double height) {
    RigPose p = base;
    for (size_t c = 0; c < rig.controls.size(); ++c)
        for (int a = 0; a < 3; ++a) {
            p.channels[c].translate[a] += float(0.02 * height * std::sin(1.3 * double(c) + 2.1 * a + 0.4));
            p.channels[c].rotate[a] += float(12.0 * std::sin(0.7 * double(c) + 1.9 * a + 1.1));
        }
    for (size_t a = 0; a < rig.attributes.size(); ++a) {
        const RigAttribute& attr = rig.attributes[a];
        if (attr.unit == AttributeUnit::Degrees || attr.unit == AttributeUnit::Percent) p.attributes[a] = attr.min + 0.37f * (attr.max - attr.min);
    }
    return p;
}

Dependence dependence(Evaluator& eval, const RigPose& first, double height) {
    const size_t n = eval.skeleton.joints.size();
    Dependence d{std::vector<std::set<int>>(n), std::vector<std::set<int>>(n), std::vector<bool>(n, false)};
    probe(eval, first, height, d);
    probe(eval, generic_pose(eval.rig, first, height), height, d);
    return d;
}

int id_of(const BoundCurve& b) { return b.control * kChannelCount + b.channel; }

bool varies(const AnimCurve& c) {
    for (const AnimKey& k : c.keys)
        if (k.value != c.keys.front().value) return true;
    return false;
}

// The keyed, varying curves of the channels `ids` (control * 6 + channel).
std::vector<const AnimCurve*> varying_curves(const BoundClip& bound, const std::set<int>& ids) {
    std::vector<const AnimCurve*> out;
    for (const BoundCurve& b : bound.curves)
        if (b.attribute < 0 && ids.count(id_of(b)) && varies(*b.curve)) out.push_back(b.curve);
    return out;
}

// The interpolations of the curves' segments that lie (partly) inside the clip's range.
std::set<Interpolation> interpolations(const std::vector<const AnimCurve*>& curves, const Clip& clip) {
    std::set<Interpolation> out;
    for (const AnimCurve* c : curves)
        for (size_t i = 0; i + 1 < c->keys.size(); ++i)
            if (c->keys[i].frame < float(clip.end) && c->keys[i + 1].frame > float(clip.start)) out.insert(c->keys[i].interp);
    return out;
}

// The clip's first and last frames and every key of the curves between them.
std::vector<float> knot_frames(const std::vector<const AnimCurve*>& curves, const Clip& clip) {
    std::set<float> frames{float(clip.start), float(clip.end)};
    for (const AnimCurve* c : curves)
        for (const AnimKey& k : c->keys)
            if (k.frame > float(clip.start) && k.frame < float(clip.end)) frames.insert(k.frame);
    return {frames.begin(), frames.end()};
}

// The curve's slope (value per frame) just before (right = false) or after `frame`.
float curve_slope(const AnimCurve& curve, float frame, bool right) {
    const std::vector<AnimKey>& k = curve.keys;
    if (k.size() < 2 || frame < k.front().frame || frame > k.back().frame) return 0.0f;
    if ((right && frame >= k.back().frame) || (!right && frame <= k.front().frame)) return 0.0f;
    size_t i = 0;
    while (i + 2 < k.size() && (right ? k[i + 1].frame <= frame : k[i + 1].frame < frame)) ++i;
    const AnimKey &a = k[i], &b = k[i + 1];
    const float h = b.frame - a.frame, s = (frame - a.frame) / h;
    switch (a.interp) {
        case Interpolation::Stepped: return 0.0f;
        case Interpolation::Linear: return (b.value - a.value) / h;
        case Interpolation::Smooth: break;
    }
    // d/ds of sample_curve's Hermite, over h.
    const float m0 = auto_tangent(curve, i) * h, m1 = auto_tangent(curve, i + 1) * h;
    return ((6 * s * s - 6 * s) * (a.value - b.value) + (3 * s * s - 4 * s + 1) * m0 + (3 * s * s - 2 * s) * m1) / h;
}

class Keeper {
public:
    Keeper(const Rig& rig, const ExportSkeleton& skeleton, const Clip& clip, const RigPose& base, const BakedClip& baked)
        : rig_(rig), clip_(clip), base_(base), baked_(baked), bound_(bind_clip(rig, clip)), eval_(rig, skeleton) {}

    void run(BakedClip& out) {
        RigPose first = base_;
        sample_bound_clip(bound_, float(clip_.start), first);
        const Dependence d = dependence(eval_, first, rig_.height);
        const size_t n = baked_.frames.front().local.size();
        out.translation_keys.assign(n, {});
        out.rotation_keys.assign(n, {});
        for (size_t e = 0; e < n; ++e) {
            std::set<int> controls;
            for (int id : d.translation[e]) controls.insert(id / kChannelCount);
            for (int id : d.rotation[e]) controls.insert(id / kChannelCount);
            if (d.attribute[e] || controls.size() > 1) continue;  // more than one input: baked
            out.translation_keys[e] = verified(e, translation(e, d.translation[e], first), false);
            out.rotation_keys[e] = verified(e, rotation(e, d.rotation[e]), true);
        }
    }

private:
    const LocalPose& at(float frame) {
        const float whole = std::round(frame);
        if (whole == frame && frame >= float(clip_.start) && frame <= float(clip_.end)) return baked_.frames[size_t(int(frame) - clip_.start)];
        auto it = extra_.find(frame);
        if (it == extra_.end()) {
            RigPose p = base_;
            sample_bound_clip(bound_, frame, p);
            it = extra_.emplace(frame, eval_(p)).first;
        }
        return it->second;
    }
    float seconds(float frame) const { return float(double(frame - float(clip_.start)) / clip_.fps); }

    static glm::dvec4 vec(const JointTransform& j, bool rotation) {
        return rotation ? glm::dvec4(j.rotation.x, j.rotation.y, j.rotation.z, j.rotation.w) : glm::dvec4(j.translation, 0.0);
    }

    KeptChannel keys_at(size_t e, const std::vector<float>& frames, KeptInterpolation interp, bool rotation) {
        KeptChannel c;
        c.interp = interp;
        glm::dvec4 previous(0.0, 0.0, 0.0, 1.0);
        for (float f : frames) {
            glm::dvec4 v = vec(at(f).local[e], rotation);
            if (rotation && !c.times.empty() && glm::dot(v, previous) < 0.0) v = -v;  // one hemisphere: slerp the short way
            previous = v;
            c.times.push_back(seconds(f));
            c.values.push_back(v);
        }
        return c;
    }

    KeptChannel translation(size_t e, const std::set<int>& ids, const RigPose& first) {
        const std::vector<const AnimCurve*> curves = varying_curves(bound_, ids);
        const std::vector<float> frames = knot_frames(curves, clip_);
        const std::set<Interpolation> kinds = interpolations(curves, clip_);
        if (kinds.empty() || kinds == std::set<Interpolation>{Interpolation::Stepped}) return keys_at(e, frames, KeptInterpolation::Step, false);
        if (kinds == std::set<Interpolation>{Interpolation::Linear}) return keys_at(e, frames, KeptInterpolation::Linear, false);
        if (kinds.count(Interpolation::Stepped)) return {};
        // Smooth: translation = c + M * translate, so its slope is M times the channels' slopes.
        const int control = *ids.begin() / kChannelCount;
        glm::dmat3 m(0.0);
        for (const BoundCurve& b : bound_.curves)
            if (b.attribute < 0 && b.control == control && b.channel >= 3 && ids.count(id_of(b)) && varies(*b.curve))
                return {};  // moved by a turning rotation too: not affine in the keys
        for (int id : ids) {
            const int ch = id % kChannelCount;
            if (ch >= 3) continue;  // held: a constant part of c
            RigPose p = first;
            const float delta = float(0.05 * rig_.height);
            p.channels[control].translate[ch] += delta;
            m[ch] = (eval_(p).local[e].translation - at(float(clip_.start)).local[e].translation) / double(delta);
        }
        const std::array<const AnimCurve*, 3> by_axis = axis_curves(control);
        KeptChannel c = keys_at(e, frames, KeptInterpolation::CubicSpline, false);
        std::vector<glm::dvec4> triplets;
        for (size_t k = 0; k < frames.size(); ++k) {
            glm::dvec3 in(0.0), out(0.0);
            for (int a = 0; a < 3; ++a)
                if (by_axis[a]) in[a] = curve_slope(*by_axis[a], frames[k], false), out[a] = curve_slope(*by_axis[a], frames[k], true);
            triplets.push_back(glm::dvec4(m * in * double(clip_.fps), 0.0));  // per frame to per second
            triplets.push_back(c.values[k]);
            triplets.push_back(glm::dvec4(m * out * double(clip_.fps), 0.0));
        }
        c.values = triplets;
        return c;
    }

    std::array<const AnimCurve*, 3> axis_curves(int control) const {
        std::array<const AnimCurve*, 3> out{nullptr, nullptr, nullptr};
        for (const BoundCurve& b : bound_.curves)
            if (b.attribute < 0 && b.control == control && b.channel < 3) out[b.channel] = b.curve;
        return out;
    }

    KeptChannel rotation(size_t e, const std::set<int>& ids) {
        const std::vector<const AnimCurve*> curves = varying_curves(bound_, ids);
        std::vector<float> frames = knot_frames(curves, clip_);
        const std::set<Interpolation> kinds = interpolations(curves, clip_);
        if (kinds.empty() || kinds == std::set<Interpolation>{Interpolation::Stepped}) return keys_at(e, frames, KeptInterpolation::Step, true);
        if (curves.size() != 1 || kinds != std::set<Interpolation>{Interpolation::Linear}) return {};
        // One axis at a steady rate: split the segments that turn more than kMaxLinearTurn.
        std::vector<float> split{frames.front()};
        for (size_t k = 1; k < frames.size(); ++k) {
            const float turn = std::abs(sample_curve(*curves[0], frames[k]) - sample_curve(*curves[0], frames[k - 1]));
            const int pieces = std::max(1, int(std::ceil(turn / kMaxLinearTurn)));
            for (int p = 1; p < pieces; ++p) split.push_back(frames[k - 1] + (frames[k] - frames[k - 1]) * float(p) / float(pieces));
            split.push_back(frames[k]);
        }
        return keys_at(e, split, KeptInterpolation::Linear, true);
    }

    // The channel, if glTF's sampling of it gives every baked frame back; else empty (baked).
    KeptChannel verified(size_t e, KeptChannel c, bool rotation) const {
        if (c.empty()) return c;
        for (size_t f = 0; f < baked_.frames.size(); ++f) {
            const glm::dvec4 v = sample_kept(c, float(double(f) / clip_.fps), rotation);
            const JointTransform& j = baked_.frames[f].local[e];
            const bool off = rotation ? rotation_angle(glm::dquat(v.w, v.x, v.y, v.z), j.rotation) > kRotationTolerance
                                      : glm::distance(glm::dvec3(v), j.translation) > kTranslationTolerance * rig_.height;
            if (off) return {};
        }
        return c;
    }

    const Rig& rig_;
    const Clip& clip_;
    const RigPose& base_;
    const BakedClip& baked_;
    const BoundClip bound_;
    Evaluator eval_;
    std::map<float, LocalPose> extra_;  // evaluations at frames between the clip's whole frames
};

}  // namespace

void keep_keys(const Rig& rig, const ExportSkeleton& skeleton, const Clip& clip, const RigPose& base, BakedClip& baked) {
    if (baked.frames.empty()) return;
    Keeper(rig, skeleton, clip, base, baked).run(baked);
}

}  // namespace rs
