#include "core/export/fbx_takes.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

constexpr int32_t kKeyConstant = 0x00000002, kKeyLinear = 0x00000004;  // FBX key interpolation flags

// One axis of one joint over the clip's frames.
void add_curve(FbxObjects& objects, int64_t curve_node, const char* axis, const std::vector<int64_t>& times,
               const std::vector<float>& values) {
    int64_t id = 0;
    FbxRecord& curve = objects.add("AnimationCurve", "", "AnimCurve", "", &id);
    curve.add(FbxRecord("Default")).f64(values.empty() ? 0.0 : values[0]);
    curve.add(FbxRecord("KeyVer")).i32(4008);
    curve.add(FbxRecord("KeyTime")).i64s(times);
    curve.add(FbxRecord("KeyValueFloat")).f32s(values);
    // One attribute set shared by every key: its flags and four floats of tangent data (unused).
    const std::vector<int32_t> flags{times.size() > 1 ? kKeyLinear : kKeyConstant};
    const std::vector<float> data{0.0f, 0.0f, 0.0f, 0.0f};
    const std::vector<int32_t> ref_count{int32_t(times.size())};
    curve.add(FbxRecord("KeyAttrFlags")).i32s(flags);
    curve.add(FbxRecord("KeyAttrDataFloat")).f32s(data);
    curve.add(FbxRecord("KeyAttrRefCount")).i32s(ref_count);
    objects.connect(id, curve_node, std::string("d|") + axis);
}

// The curve node of one channel ("T" or "R"): its three axes, keyed at `times`.
void add_channel(FbxObjects& objects, int64_t layer, int64_t model, const char* name, const char* property,
                 const std::vector<int64_t>& times, const std::vector<glm::dvec3>& values) {
    int64_t id = 0;
    FbxRecord& node = objects.add("AnimationCurveNode", name, "AnimCurveNode", "", &id);
    FbxRecord& props = node.add(FbxRecord("Properties70"));
    const char* axes[3] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k) fbx_p_number(props, std::string("d|") + axes[k], values[0][k]);
    objects.connect(id, layer);
    objects.connect(id, model, property);
    for (int k = 0; k < 3; ++k) {
        std::vector<float> axis;
        for (const glm::dvec3& v : values) axis.push_back(float(v[k]));
        add_curve(objects, id, axes[k], times, axis);
    }
}

// Euler angles per frame, each set moved by whole turns to the one nearest the previous frame's.
std::vector<glm::dvec3> unwound_rotations(const BakedClip& clip, size_t joint) {
    std::vector<glm::dvec3> out;
    for (const LocalPose& frame : clip.frames) {
        glm::dvec3 e = fbx_euler_xyz_degrees(frame.local[joint].rotation);
        if (!out.empty())
            for (int k = 0; k < 3; ++k) e[k] += 360.0 * std::round((out.back()[k] - e[k]) / 360.0);
        out.push_back(e);
    }
    return out;
}

}  // namespace

int64_t add_fbx_takes(FbxObjects& objects, const std::vector<BakedClip>& clips, const std::vector<int64_t>& joint_models) {
    int64_t longest = 0;
    for (const BakedClip& clip : clips) {
        if (clip.frames.empty()) continue;
        std::vector<int64_t> times;
        for (size_t f = 0; f < clip.frames.size(); ++f) times.push_back(int64_t(std::llround(double(f) * double(kFbxSecond) / clip.fps)));
        longest = std::max(longest, times.back());

        int64_t stack = 0, layer = 0;
        FbxRecord& s = objects.add("AnimationStack", clip.name, "AnimStack", "", &stack);
        FbxRecord& sp = s.add(FbxRecord("Properties70"));
        fbx_p_time(sp, "LocalStart", 0);
        fbx_p_time(sp, "LocalStop", times.back());
        fbx_p_time(sp, "ReferenceStart", 0);
        fbx_p_time(sp, "ReferenceStop", times.back());
        objects.add("AnimationLayer", "BaseLayer", "AnimLayer", "", &layer);
        objects.connect(layer, stack);

        for (size_t e = 0; e < joint_models.size(); ++e) {
            std::vector<glm::dvec3> translation;
            for (const LocalPose& frame : clip.frames) translation.push_back(frame.local[e].translation);
            add_channel(objects, layer, joint_models[e], "T", "Lcl Translation", times, translation);
            add_channel(objects, layer, joint_models[e], "R", "Lcl Rotation", times, unwound_rotations(clip, e));
        }
    }
    return longest;
}

}  // namespace rs
