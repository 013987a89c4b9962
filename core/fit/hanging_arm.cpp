// A piece of a horizontal section is a leg when the leg's track has a section at that height
// whose box it overlaps; the arm's end is the lowest other piece wholly on its side. The arm is
// followed upwards (track_limb) until its section crosses the mirror plane or grows past the
// tracker's limit: it has met the torso.
#include "core/fit/hanging_arm.h"

#include <cmath>
#include <limits>

namespace rs {

namespace {

bool near_leg(const SliceCluster& c, const BodyParts& parts, float y) {
    for (const auto* legs : {&parts.left_legs, &parts.right_legs})
        for (const LimbTrack& leg : *legs)
            for (const LimbSample& s : leg.samples)
                if (std::abs(s.value - y) <= 0.5f * parts.step + 1e-6f && distance_to_section(c, s.piece.centre, 1) <= section_width(s.piece, 1))
                    return true;
    return false;
}

bool on_side(const SliceCluster& c, float sign) { return (sign > 0 ? c.lo.x : -c.hi.x) > 0.0f; }

}  // namespace

std::vector<glm::vec3> find_hanging_arm(const MeshSlicer& s, const BodyParts& parts, float crotch, float sign) {
    const float lowest = parts.ground + kFootSliceFraction * parts.height;
    const float highest = crotch + (crotch - parts.ground);
    for (float y = lowest; y < highest; y += parts.step) {
        const SliceCluster* tip = nullptr;
        const std::vector<SliceCluster> pieces = s.slice(1, y, parts.link);
        for (const SliceCluster& c : pieces)  // longest first
            if (on_side(c, sign) && !near_leg(c, parts, y) && c.lo.y >= parts.ground) {
                tip = &c;
                break;
            }
        if (!tip) continue;
        TrackOptions o;
        o.axis = 1;
        o.start = y;
        o.step = parts.step;
        o.max_steps = static_cast<int>((s.bounds().max.y - y) / parts.step);
        o.link = parts.link;
        o.grow_limit = std::numeric_limits<float>::max();  // claws, then a hand: growth says nothing here
        const LimbTrack track = track_limb(s, o, tip->centre, [&](const SliceCluster& c) { return !on_side(c, sign); });
        if (!track.joined || track.samples.size() < 4) return {};
        const LimbSample& last = track.samples.back();
        std::vector<glm::vec3> line;
        glm::vec3 shoulder = last.piece.centre;
        shoulder.y = track.end_value + section_width(last.piece, 1);
        line.push_back(shoulder);
        for (size_t i = track.samples.size(); i-- > 0;) line.push_back(track.samples[i].piece.centre);
        line.push_back({line.back().x, y - 0.5f * parts.step, line.back().z});
        return line;
    }
    return {};
}

}  // namespace rs
