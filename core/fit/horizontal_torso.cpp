// The spine and neck of a horizontal biped. The hips sit over the legs' tops; the chest over
// the arms' roots; between them each spine joint at the template's arc-length fraction of the
// way, lifted to the middle of the body's Z section there. The neck and head: the centres of
// the Z sections from the snout back to the chest, the template's neck and head widgets at their
// arc-length fractions along the chest-to-snout line.
#include "core/fit/horizontal_torso.h"
#include "core/fit/snout_line.h"

#include <algorithm>
#include <cmath>

namespace rs {

bool torso_is_horizontal(const MeshSlicer& s, const BodyParts& parts, float crotch) {
    const float top = s.bounds().max.y;
    if (!(top > crotch)) return false;
    for (const SliceCluster& c : s.slice(1, 0.5f * (crotch + top), parts.link))  // longest first
        if (c.lo.x <= 0.0f && c.hi.x >= 0.0f) return c.size().z > top - crotch;
    return false;
}

glm::vec3 body_section_middle(const MeshSlicer& s, float link, float z, float y_min, bool& found) {
    found = false;
    for (const SliceCluster& c : s.slice(2, z, link)) {  // longest first
        if (c.lo.x > 0.0f || c.hi.x < 0.0f || c.hi.y < y_min) continue;
        found = true;
        return {0.0f, 0.5f * (std::max(c.lo.y, y_min) + c.hi.y), z};
    }
    return {0.0f, y_min, z};
}

namespace {

// The neck and head from the chest to the snout (the front-most point above the crotch).
void fit_neck_to_snout(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, float crotch) {
    const glm::vec3 chest = t.at("C_chest_wdg");
    const std::vector<glm::vec3> line = snout_line(s, parts, chest, chest.z, crotch);
    if (line.empty()) {
        t.report.notes.push_back("no head in front of the chest: template placement kept for the neck and head");
        return;
    }
    const std::vector<std::string> chain = {"C_chest_wdg", "C_neck1_wdg", "C_neck2_wdg", "C_head_wdg", "C_headEnd_wdg"};
    const std::vector<float> f = chain_fractions(t, chain);
    for (size_t i = 1; i < chain.size(); ++i) t.put(chain[i], along_polyline(line, f[i]), kConfidenceMeasured);
    // The jaw keeps its place relative to the head, turned and scaled with it.
    const glm::vec3 p0 = t.template_at("C_head_wdg"), p1 = t.template_at("C_headEnd_wdg");
    for (const char* n : {"C_jaw_wdg", "C_jawEnd_wdg"})
        t.put(n, map_similar(t.template_at(n), p0, p1, t.at("C_head_wdg"), t.at("C_headEnd_wdg")), kConfidenceDerived);
}

}  // namespace

void fit_horizontal_spine(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, float crotch, const glm::vec3& hips,
                          const glm::vec3* shoulder) {
    const std::vector<std::string> spine = {"C_hips_wdg", "C_spine1_wdg", "C_spine2_wdg", "C_spine3_wdg", "C_chest_wdg"};
    // Without arms: the chest as far in front of the hips as the template has it above them.
    const float chest_z = shoulder ? shoulder->z : hips.z + (t.template_at("C_chest_wdg").y - t.template_at("C_hips_wdg").y);
    const std::vector<float> f = chain_fractions(t, spine);
    for (size_t i = 0; i < spine.size(); ++i) {
        bool found = false;
        const glm::vec3 c = i == 0 ? hips : body_section_middle(s, parts.link, glm::mix(hips.z, chest_z, f[i]), crotch, found);
        t.put(spine[i], c, i == 0 || found ? kConfidenceMeasured : kConfidenceTemplate);
    }
    fit_neck_to_snout(t, s, parts, crotch);
}

}  // namespace rs
