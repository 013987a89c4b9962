// Heights of the leg joints scale with the spine's height above the foot (the template's
// joints are fractions of its chest and pelvis heights); X and Z come from the leg's sections
// where the leg is free, and from its top section above that (inside the body).
#include "core/fit/fit_quadruped.h"

#include "core/fit/fit_tail.h"
#include "core/fit/snout_line.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rs {

namespace {

glm::vec3 symmetric(const glm::vec3& left, const glm::vec3& right) { return 0.5f * (left + mirror_point(right)); }

// Middle of the body's front-to-back section at z: the biggest piece crossing the mirror plane
// that reaches above y_min. Falls back to `fallback` when there is none.
glm::vec3 body_centre(const MeshSlicer& s, const BodyParts& parts, float z, float y_min, const glm::vec3& fallback, bool& found,
                      float height_in_body) {
    found = false;
    for (const SliceCluster& c : s.slice(2, z, parts.link)) {  // biggest first
        if (c.lo.x > 0.0f || c.hi.x < 0.0f || c.hi.y < y_min) continue;
        found = true;
        const float bottom = std::max(c.lo.y, y_min);
        return {0.0f, bottom + height_in_body * (c.hi.y - bottom), z};
    }
    return fallback;
}

struct LegFit {
    float top_z = 0.0f, spine_y = 0.0f;
};

// One leg pair: `chain` from the top joint to the toe, `pivots` heel, bank in, bank out;
// `spine_widget` is the centre widget whose template height sets the scale.
LegFit fit_leg(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, int index, const std::vector<std::string>& chain,
               const std::vector<std::string>& pivots, const std::string& spine_widget, float body_z) {
    const LimbTrack& l = parts.left_legs[index];
    const LimbTrack& r = parts.right_legs[index];
    const float top = 0.5f * (l.end_value + r.end_value);
    const glm::vec3 top_c = symmetric(track_centre(l, top), track_centre(r, top));
    LegFit fit;
    fit.top_z = top_c.z;
    bool found = false;
    const glm::vec3 body = body_centre(s, parts, body_z, top, {0.0f, top + 0.2f * parts.height, body_z}, found, t.params.spine_height_in_body);
    fit.spine_y = body.y;
    const float ground = parts.ground;
    const float scale = (fit.spine_y - ground) / std::max(t.template_at(spine_widget).y - ground, 1e-6f);
    const float top_joint = ground + scale * (t.template_at(chain.front()).y - ground);
    for (const std::string& name : chain) {
        float y = ground + scale * (t.template_at(name).y - ground);
        if (name == "L_stifle_wdg") y = ground + t.params.stifle_height * (fit.spine_y - ground);
        if (name == "L_hock_wdg") y = ground + t.params.hock_height * (fit.spine_y - ground);
        if (name == "L_elbow_wdg") y = ground + t.params.elbow_height * (fit.spine_y - ground);
        if (name == "L_carpus_wdg") y = ground + t.params.carpus_height * (fit.spine_y - ground);
        glm::vec3 p = symmetric(track_centre(l, y), track_centre(r, y));
        p.y = y;
        // Inside the body the leg's line runs from its top section to the spine's end.
        if (y > top && top_joint > top) p.z = glm::mix(top_c.z, body_z, (y - top) / (top_joint - top));
        t.put(name, p, y <= top ? kConfidenceMeasured : kConfidenceDerived);
    }
    // Toe at the front of the foot's section; pivots on the ground at its outline.
    const SliceCluster& fl = l.samples.front().piece;
    const SliceCluster& fr = r.samples.front().piece;
    const glm::vec3 lo = symmetric(fl.lo, glm::vec3(fr.hi.x, fr.lo.y, fr.lo.z));
    const glm::vec3 hi = symmetric(fl.hi, glm::vec3(fr.lo.x, fr.hi.y, fr.hi.z));
    const glm::vec3 paw = t.at(chain[chain.size() - 2]);
    const std::string& toe = chain.back();
    t.put(toe, {paw.x, t.at(toe).y, hi.z}, kConfidenceMeasured);
    t.put(pivots[0], {paw.x, ground, lo.z}, kConfidenceMeasured);
    t.put(pivots[1], {lo.x, ground, paw.z}, kConfidenceMeasured);
    t.put(pivots[2], {hi.x, ground, paw.z}, kConfidenceMeasured);
    return fit;
}

void fit_neck_head(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, float chest_z, float front_top) {
    const std::vector<glm::vec3> line = snout_line(s, parts, t.at("C_chest_wdg"), chest_z, -std::numeric_limits<float>::infinity(),
                                                   [&](const SliceCluster& c) { return c.lo.y < front_top; });
    if (line.empty()) {
        t.report.notes.push_back("no head in front of the chest: template placement kept");
        return;
    }
    std::vector<std::string> chain = {"C_chest_wdg"};
    for (const char* n : {"C_neck1_wdg", "C_neck2_wdg", "C_neck3_wdg", "C_head_wdg", "C_headEnd_wdg"})
        if (t.has(n)) chain.push_back(n);
    const std::vector<float> f = chain_fractions(t, chain);
    for (size_t i = 1; i < chain.size(); ++i) t.put(chain[i], along_polyline(line, f[i]), kConfidenceMeasured);
    // Jaw and ears keep their template offsets from the head, scaled with the head's length.
    const glm::vec3 head = t.at("C_head_wdg"), end = t.at("C_headEnd_wdg");
    const float scale = glm::length(end - head) / std::max(glm::length(t.template_at("C_headEnd_wdg") - t.template_at("C_head_wdg")), 1e-6f);
    for (const char* n : {"C_jaw_wdg", "C_jawEnd_wdg", "L_ear1_wdg", "L_ear2_wdg", "L_earTip_wdg"})
        if (t.has(n)) t.put(n, head + scale * (t.template_at(n) - t.template_at("C_head_wdg")), kConfidenceDerived);
}

}  // namespace

void fit_quadruped(FitTarget& t, const MeshSlicer& s, const BodyParts& parts) {
    // The body's ends over the legs: the leg columns' tops, moved towards each other.
    const auto top_z = [&](int i) {
        const float top = 0.5f * (parts.left_legs[i].end_value + parts.right_legs[i].end_value);
        return 0.5f * (track_centre(parts.left_legs[i], top).z + track_centre(parts.right_legs[i], top).z);
    };
    const float zf0 = top_z(0), zb0 = top_z(1);
    const float zp = zb0 + t.params.pelvis_inset * (zf0 - zb0), zc = zf0 - kChestInset * (zf0 - zb0);
    const LegFit front = fit_leg(t, s, parts, 0, {"L_scapula_wdg", "L_shoulder_wdg", "L_elbow_wdg", "L_carpus_wdg", "L_frontPaw_wdg", "L_frontToe_wdg"},
                                 {"L_frontHeel_wdg", "L_frontBankIn_wdg", "L_frontBankOut_wdg"}, "C_chest_wdg", zc);
    const LegFit hind = fit_leg(t, s, parts, 1, {"L_hip_wdg", "L_stifle_wdg", "L_hock_wdg", "L_hindPaw_wdg", "L_hindToe_wdg"},
                                {"L_hindHeel_wdg", "L_hindBankIn_wdg", "L_hindBankOut_wdg"}, "C_pelvis_wdg", zp);
    // Spine from the pelvis (over the hind legs) to the chest (over the front legs).
    const std::vector<std::string> spine = {"C_pelvis_wdg", "C_spine1_wdg", "C_spine2_wdg", "C_spine3_wdg", "C_spine4_wdg", "C_chest_wdg"};
    const std::vector<float> f = chain_fractions(t, spine);
    const float front_top = 0.5f * (parts.left_legs[0].end_value + parts.right_legs[0].end_value);
    for (size_t i = 0; i < spine.size(); ++i) {
        if (!t.has(spine[i])) continue;
        const float z = glm::mix(zp, zc, f[i]);
        const float y_fallback = glm::mix(hind.spine_y, front.spine_y, f[i]);
        bool found = false;
        const glm::vec3 c = body_centre(s, parts, z, front_top, {0.0f, y_fallback, z}, found, t.params.spine_height_in_body);
        t.put(spine[i], c, found ? kConfidenceMeasured : kConfidenceTemplate);
    }
    fit_neck_head(t, s, parts, zc, front_top);
    std::vector<std::string> tail = {"C_pelvis_wdg"};
    for (const char* n : {"C_tail1_wdg", "C_tail2_wdg", "C_tail3_wdg", "C_tail4_wdg", "C_tail5_wdg", "C_tail6_wdg", "C_tailTip_wdg"})
        if (t.has(n)) tail.push_back(n);
    fit_tail(t, s, parts, tail, zp);
}

}  // namespace rs
