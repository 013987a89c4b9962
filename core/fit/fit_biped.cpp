// The biped fit. Heights along a leg follow the template's own proportions (knee and ankle as
// fractions of the hip height), their X and Z the measured leg centres; everything is computed
// on the left (+X) and mirrored, with the right leg's measures averaged in so that a slightly
// asymmetric mesh still gets one symmetric rig.
#include "core/fit/fit_biped.h"

#include "core/fit/fit_hand.h"
#include "core/fit/hanging_arm.h"
#include "core/fit/horizontal_torso.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace rs {

namespace {

// The mean of a left point and the mirror image of its right counterpart.
glm::vec3 symmetric(const glm::vec3& left, const glm::vec3& right) { return 0.5f * (left + mirror_point(right)); }

// Centre of the body's horizontal section at height y that crosses the mirror plane, nearest to
// z_hint in Z; `found` false when no section crosses it.
glm::vec3 torso_centre(const MeshSlicer& s, const BodyParts& parts, float y, float z_hint, bool& found) {
    const std::vector<SliceCluster> pieces = s.slice(1, y, parts.link);
    const SliceCluster* best = nullptr;
    for (const SliceCluster& c : pieces) {
        if (c.lo.x > 0.0f || c.hi.x < 0.0f) continue;
        if (!best || std::abs(c.centre.z - z_hint) < std::abs(best->centre.z - z_hint)) best = &c;
    }
    found = best != nullptr;
    return found ? glm::vec3(0.0f, y, best->centre.z) : glm::vec3(0.0f, y, z_hint);
}

float torso_width(const MeshSlicer& s, const BodyParts& parts, float y) {
    for (const SliceCluster& c : s.slice(1, y, parts.link))
        if (c.lo.x <= 0.0f && c.hi.x >= 0.0f) return c.size().x;
    return 0.0f;
}

struct Legs {
    float hip_y = 0.0f;
    glm::vec3 hip{0.0f};
};

// `hip_joint_y`: where the hip joints go when the body says (a horizontal torso: its middle over
// the legs); otherwise above the crotch. The knee and ankle follow the free leg either way.
Legs fit_legs(FitTarget& t, const BodyParts& parts, std::optional<float> hip_joint_y) {
    const LimbTrack& l = parts.left_legs[0];
    const LimbTrack& r = parts.right_legs[0];
    const float crotch = 0.5f * (l.end_value + r.end_value);
    const float ground = parts.ground;
    Legs legs;
    legs.hip_y = crotch + t.params.hip_above_crotch * (crotch - ground);
    const float t_hip = t.template_at("L_hip_wdg").y - t.placed.widgets[0].position.y;
    const auto leg_point = [&](const std::string& name) {
        const float frac = t_hip > 0.0f ? (t.template_at(name).y - t.placed.widgets[0].position.y) / t_hip : 0.0f;
        const float y = ground + frac * (legs.hip_y - ground);
        glm::vec3 p = symmetric(track_centre(l, y), track_centre(r, y));
        p.y = y;
        return p;
    };
    legs.hip = leg_point("L_hip_wdg");
    if (hip_joint_y) legs.hip.y = *hip_joint_y;
    t.put("L_hip_wdg", legs.hip, kConfidenceMeasured);
    t.put("L_knee_wdg", leg_point("L_knee_wdg"), kConfidenceMeasured);
    const glm::vec3 ankle = leg_point("L_ankle_wdg");
    t.put("L_ankle_wdg", ankle, kConfidenceMeasured);
    // The foot: the lowest section, heel at its back, toe at its front, banks at its sides.
    const SliceCluster& fl = l.samples.front().piece;
    const SliceCluster& fr = r.samples.front().piece;
    const glm::vec3 lo = symmetric(fl.lo, glm::vec3(fr.hi.x, fr.lo.y, fr.lo.z));
    const glm::vec3 hi = symmetric(fl.hi, glm::vec3(fr.lo.x, fr.hi.y, fr.hi.z));
    const float x = 0.5f * (lo.x + hi.x);
    const float heel_t = t.template_at("L_heel_wdg").z, toe_t = t.template_at("L_toe_wdg").z;
    const float ball_f = toe_t != heel_t ? (t.template_at("L_ball_wdg").z - heel_t) / (toe_t - heel_t) : 0.7f;
    const float ball_z = lo.z + ball_f * (hi.z - lo.z);
    const float scale = (legs.hip_y - ground) / std::max(t_hip, 1e-6f);
    const auto y_of = [&](const std::string& n) { return ground + scale * (t.template_at(n).y - t.placed.widgets[0].position.y); };
    t.put("L_ball_wdg", {x, y_of("L_ball_wdg"), ball_z}, kConfidenceMeasured);
    t.put("L_toe_wdg", {x, y_of("L_toe_wdg"), hi.z}, kConfidenceMeasured);
    t.put("L_heel_wdg", {ankle.x, ground, lo.z}, kConfidenceMeasured);
    t.put("L_bankIn_wdg", {lo.x, ground, ball_z}, kConfidenceMeasured);
    t.put("L_bankOut_wdg", {hi.x, ground, ball_z}, kConfidenceMeasured);
    return legs;
}

struct Arm {
    bool found = false;
    glm::vec3 shoulder{0.0f}, tip{0.0f};
    std::vector<glm::vec3> line;  // shoulder to hand tip
};

// The arm of one side (sign +1 left), from the vertex furthest out above the crotch inwards.
Arm find_arm(const MeshSlicer& s, const BodyParts& parts, float crotch, float sign, float shoulder_inset) {
    Arm arm;
    const glm::vec3* tip = nullptr;
    for (const glm::vec3& p : s.positions())
        if (p.y > crotch && std::isfinite(p.x) && (!tip || sign * p.x > sign * tip->x)) tip = &p;
    if (!tip || !(sign * tip->x > 0.0f)) return arm;
    TrackOptions o;
    o.axis = 0;
    o.step = -sign * kArmStepFraction * parts.height;
    o.start = tip->x + o.step;
    o.max_steps = static_cast<int>(std::abs(tip->x) / std::abs(o.step));
    o.link = parts.link;
    // Fingers, then a palm several times wider: growth says nothing here. The arm has met the
    // torso when its section is taller than an arm can be, or reaches down past the crotch.
    o.grow_limit = std::numeric_limits<float>::max();
    const float tallest = kArmTallestSection * parts.height;
    const LimbTrack track = track_limb(s, o, *tip, [&](const SliceCluster& c) { return c.lo.y <= crotch || c.size().y > tallest; });
    if (!track.joined || track.samples.size() < 4) return arm;
    const float armpit = track.end_value;
    const float shoulder_x = armpit - sign * shoulder_inset * std::abs(tip->x - armpit);
    // The shoulder continues the line through the last sections (nearest the body).
    const size_t n = track.samples.size();
    const glm::vec3 a = track.samples[n - 1].piece.centre, b = track.samples[n - 1 - std::min<size_t>(3, n - 1)].piece.centre;
    const float denom = a.x - b.x;
    const glm::vec3 shoulder = std::abs(denom) > 0.0f ? a + (a - b) * ((shoulder_x - a.x) / denom) : a;
    arm.shoulder = {shoulder_x, shoulder.y, shoulder.z};
    arm.tip = *tip;
    arm.line.push_back(arm.shoulder);
    for (size_t i = n; i-- > 0;) arm.line.push_back(track.samples[i].piece.centre);
    arm.line.push_back(arm.tip);
    arm.found = true;
    return arm;
}

// An arm hanging from the torso (hanging_arm.h), as find_arm returns one.
Arm find_arm_hanging(const MeshSlicer& s, const BodyParts& parts, float crotch, float sign) {
    Arm arm;
    arm.line = find_hanging_arm(s, parts, crotch, sign);
    arm.found = !arm.line.empty();
    if (arm.found) arm.shoulder = arm.line.front(), arm.tip = arm.line.back();
    return arm;
}

// Both arms, reaching out (find_arm) or else hanging; `found` false when neither way finds both.
std::pair<Arm, Arm> find_arms(const MeshSlicer& s, const BodyParts& parts, float crotch, float shoulder_inset) {
    std::pair<Arm, Arm> arms{find_arm(s, parts, crotch, 1.0f, shoulder_inset), find_arm(s, parts, crotch, -1.0f, shoulder_inset)};
    if (arms.first.found && arms.second.found) return arms;
    return {find_arm_hanging(s, parts, crotch, 1.0f), find_arm_hanging(s, parts, crotch, -1.0f)};
}

// The arms fitted; returns the shoulder, or nothing when no arms were found.
std::optional<glm::vec3> fit_arms_to_mesh(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, float crotch) {
    const auto [l, r] = find_arms(s, parts, crotch, t.params.shoulder_inset);
    if (!l.found || !r.found) {
        t.report.notes.push_back("arms not found (no limb reaching out from the torso or hanging beside it): template placement kept");
        for (const char* n : {"L_clavicle_wdg", "L_shoulder_wdg", "L_elbow_wdg", "L_wrist_wdg"}) t.put(n, t.at(n), kConfidenceTemplate);
        return std::nullopt;
    }
    const std::vector<glm::vec3> line = symmetric_polyline(l.line, r.line);
    const std::vector<std::string> chain = {"L_shoulder_wdg", "L_elbow_wdg", "L_wrist_wdg", "L_middleTip_wdg"};
    const std::vector<float> f = chain_fractions(t, chain);
    const glm::vec3 shoulder = line.front(), tip = line.back();
    const glm::vec3 elbow = along_polyline(line, f[1]), wrist = along_polyline(line, f[2]);
    // The clavicle keeps its template offset from the shoulder, scaled with the shoulder width.
    const float ratio = t.template_at("L_shoulder_wdg").x > 0.0f ? shoulder.x / t.template_at("L_shoulder_wdg").x : 1.0f;
    t.put("L_clavicle_wdg", shoulder + ratio * (t.template_at("L_clavicle_wdg") - t.template_at("L_shoulder_wdg")),
          kConfidenceDerived);
    t.put("L_shoulder_wdg", shoulder, kConfidenceMeasured);
    t.put("L_elbow_wdg", elbow, kConfidenceMeasured);
    t.put("L_wrist_wdg", wrist, kConfidenceMeasured);
    carry_subtree(t, "L_wrist_wdg", "L_wrist_wdg", "L_middleTip_wdg", wrist, tip, kConfidenceDerived);
    const HandFit hand = fit_hand(t, s, parts.link);
    if (hand.found && hand.mitten) t.report.notes.push_back("no separate fingers: the finger chains are spread inside the hand");
    return shoulder;
}

// An appendage's line from its base (where it leaves the skull) to the top of the mesh.
std::vector<glm::vec3> appendage_line(const LimbTrack& track, float top) {
    std::vector<glm::vec3> line;
    for (size_t i = track.samples.size(); i-- > 0;) line.push_back(track.samples[i].piece.centre);
    line.push_back({line.back().x, top, line.back().z});
    return line;
}

// The ear chains (ear.json, added by place_and_fit) along the appendages, their first joint
// inside the skull between the head joint and the appendage's base.
void fit_ears(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, const glm::vec3& head) {
    const std::vector<std::string> chain = {"L_ear1_wdg", "L_ear2_wdg", "L_ear3_wdg", "L_earTip_wdg"};
    for (const std::string& n : chain)
        if (!t.has(n)) return;
    if (!parts.ears.found || parts.ears.left.samples.empty() || parts.ears.right.samples.empty()) {
        t.report.notes.push_back("no ears or horns rise from the skull: the ear chains keep the template placement");
        return;
    }
    const float top = s.bounds().max.y;
    std::vector<glm::vec3> line = symmetric_polyline(appendage_line(parts.ears.left, top), appendage_line(parts.ears.right, top));
    line.insert(line.begin(), glm::mix(head, line.front(), kEarRootFraction));
    put_chain(t, chain, line, kConfidenceMeasured);
    t.put(chain.front(), t.at(chain.front()), kConfidenceDerived);
}

}  // namespace

void fit_biped(FitTarget& t, const MeshSlicer& s, const BodyParts& parts) {
    const float crotch = 0.5f * (parts.left_legs[0].end_value + parts.right_legs[0].end_value);
    if (torso_is_horizontal(s, parts, crotch)) {
        t.report.notes.push_back("the torso lies horizontally: the spine follows its front-to-back sections");
        const float z = 0.5f * (track_centre(parts.left_legs[0], crotch).z + track_centre(parts.right_legs[0], crotch).z);
        bool found = false;  // without a section there, the hips stay at the crotch
        const glm::vec3 hips = body_section_middle(s, parts.link, z, crotch, found);
        fit_legs(t, parts, hips.y);
        const std::optional<glm::vec3> shoulder = fit_arms_to_mesh(t, s, parts, crotch);
        fit_horizontal_spine(t, s, parts, crotch, hips, shoulder ? &*shoulder : nullptr);
        fit_ears(t, s, parts, t.at("C_head_wdg"));
        return;
    }
    const Legs legs = fit_legs(t, parts, std::nullopt);
    const std::optional<glm::vec3> shoulder = fit_arms_to_mesh(t, s, parts, crotch);
    const float shoulder_y = shoulder ? shoulder->y : t.at("L_shoulder_wdg").y;
    float top = s.bounds().max.y;
    // Spine: hips above the hip joints by the template's offset, the chest at the template's
    // fraction of the way to the shoulder line, each centred in the torso's section.
    const float t_hips = t.template_at("C_hips_wdg").y, t_sh = t.template_at("L_shoulder_wdg").y;
    const float hips_y = legs.hip_y + (t_hips - t.template_at("L_hip_wdg").y) * (legs.hip_y - parts.ground) /
                                          std::max(t.template_at("L_hip_wdg").y - parts.ground, 1e-6f);
    bool found = false;
    float z = legs.hip.z;
    const std::vector<std::string> spine = {"C_hips_wdg", "C_spine1_wdg", "C_spine2_wdg", "C_spine3_wdg", "C_chest_wdg"};
    for (const std::string& name : spine) {
        const float frac = t_sh != t_hips ? (t.template_at(name).y - t_hips) / (t_sh - t_hips) : 0.0f;
        const glm::vec3 c = torso_centre(s, parts, hips_y + frac * (shoulder_y - hips_y), z, found);
        t.put(name, c, found ? kConfidenceMeasured : kConfidenceTemplate);
        z = c.z;
    }
    // Neck: the narrowest torso section between the shoulder line and the top's lower part.
    float neck_y = shoulder_y, narrowest = 0.0f;
    const int steps = 30;
    for (int i = 1; i < steps; ++i) {
        const float y = shoulder_y + (top - shoulder_y) * 0.6f * static_cast<float>(i) / steps;
        const float w = torso_width(s, parts, y);
        if (w > 0.0f && (narrowest == 0.0f || w < narrowest)) narrowest = w, neck_y = y;
    }
    // The skull's top: the last section above the neck that still crosses the mirror plane
    // (ears, horns or antlers rising from the head split into one piece per side).
    float skull = neck_y;
    for (float y = neck_y; y <= top; y += parts.step) {
        if (torso_width(s, parts, y) <= 0.0f) break;
        skull = y;
    }
    if (parts.ears.found) skull = std::min(skull, parts.ears.base);
    top = std::min(top, skull + parts.step);
    const auto centred = [&](float y) { return torso_centre(s, parts, y, z, found); };
    t.put("C_neck1_wdg", centred(glm::mix(shoulder_y, neck_y, 0.4f)), kConfidenceMeasured);
    t.put("C_neck2_wdg", centred(glm::mix(shoulder_y, neck_y, 0.8f)), kConfidenceMeasured);
    const glm::vec3 head = centred(neck_y + 0.1f * (top - neck_y));
    t.put("C_head_wdg", head, kConfidenceMeasured);
    const glm::vec3 head_end = centred(top - 0.02f * (top - neck_y));
    t.put("C_headEnd_wdg", {0.0f, top, head_end.z}, kConfidenceMeasured);
    const float head_scale = (top - head.y) / std::max(t.template_at("C_headEnd_wdg").y - t.template_at("C_head_wdg").y, 1e-6f);
    for (const char* n : {"C_jaw_wdg", "C_jawEnd_wdg"})
        t.put(n, head + head_scale * (t.template_at(n) - t.template_at("C_head_wdg")), kConfidenceDerived);
    fit_ears(t, s, parts, head);
}

}  // namespace rs
