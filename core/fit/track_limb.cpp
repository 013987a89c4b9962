// The median rather than the running maximum sets the growth test, so one thick section (a
// knee, a cuff) does not raise the bar for the rest of the limb.
#include "core/fit/track_limb.h"

#include <algorithm>
#include <cmath>

namespace rs {

float section_width(const SliceCluster& c, int axis) {
    const glm::vec3 s = c.size();
    return std::max(s[(axis + 1) % 3], s[(axis + 2) % 3]);
}

float distance_to_section(const SliceCluster& c, const glm::vec3& p, int axis) {
    float d2 = 0.0f;
    for (int k = 0; k < 3; ++k) {
        if (k == axis) continue;
        const float d = std::max({c.lo[k] - p[k], 0.0f, p[k] - c.hi[k]});
        d2 += d * d;
    }
    return std::sqrt(d2);
}

namespace {

float in_plane_distance(const glm::vec3& a, const glm::vec3& b, int axis) {
    glm::vec3 d = a - b;
    d[axis] = 0.0f;
    return glm::length(d);
}

float median(std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

}  // namespace

LimbTrack track_limb(const MeshSlicer& slicer, const TrackOptions& o, const glm::vec3& seed,
                     const std::function<bool(const SliceCluster&)>& stop) {
    LimbTrack track;
    glm::vec3 last = seed;
    std::vector<float> widths;
    for (int i = 0; i < o.max_steps; ++i) {
        const float value = o.start + o.step * static_cast<float>(i);
        const std::vector<SliceCluster> pieces = slicer.slice(o.axis, value, o.link);
        const SliceCluster* best = nullptr;
        float best_d = 0.0f;
        for (const SliceCluster& c : pieces) {
            const float d = distance_to_section(c, last, o.axis) + 0.25f * in_plane_distance(c.centre, last, o.axis);
            if (!best || d < best_d) best = &c, best_d = d;
        }
        track.end_value = value;
        if (!best) return track;
        // A section far from the last one is another part, not the limb's continuation.
        if (!track.samples.empty() && distance_to_section(*best, last, o.axis) > 2.0f * std::abs(o.step) + o.link) return track;
        const float w = section_width(*best, o.axis);
        if (widths.size() >= 2 && w > o.grow_limit * median(widths)) {
            track.joined = true;
            return track;
        }
        if (stop && stop(*best)) {
            track.joined = true;
            return track;
        }
        widths.push_back(w);
        track.samples.push_back({value, *best});
        last = best->centre;
    }
    return track;
}

glm::vec3 track_centre(const LimbTrack& track, float value) {
    const auto& s = track.samples;
    if (s.empty()) return glm::vec3(0.0f);
    if (s.size() == 1) return s[0].piece.centre;
    const bool rising = s.back().value > s.front().value;
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        const float a = s[i].value, b = s[i + 1].value;
        const bool inside = rising ? (value >= a && value <= b) : (value <= a && value >= b);
        if (inside) {
            const float t = (value - a) / (b - a);
            return glm::mix(s[i].piece.centre, s[i + 1].piece.centre, t);
        }
    }
    const bool before = rising ? value < s.front().value : value > s.front().value;
    return before ? s.front().piece.centre : s.back().piece.centre;
}

}  // namespace rs
