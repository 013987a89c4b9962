// A move is (axis, sign): Z forward, Y up, Y down. From the start every move is tried as the
// first; each run then continues with the narrowest next section, never reversing in Y, until
// a section within reach is much thicker in X than the limb so far (the thickness across the
// mirror plane is the same however the limb is cut, the body's is far larger): the body. The
// run that meets the body is the limb towards the body; the longest run that ended freely in
// the opposite Y direction (if any) is the stretch beyond the start, prepended reversed.
#include "core/fit/follow_thin_limb.h"

#include "core/fit/track_limb.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace rs {

namespace {

struct Move {
    int axis;
    float sign;
};
constexpr std::array<Move, 3> kMoves = {{{2, 1.0f}, {1, 1.0f}, {1, -1.0f}}};

struct Run {
    std::vector<glm::vec3> line;
    std::vector<float> widths, thickness;
    bool joined = false;
    int first = -1;  // index into kMoves
};

struct Next {
    glm::vec3 centre;
    float width;      // the section's larger side in its plane: small when cut across
    float thickness;  // its X extent, the same however the limb is cut: grows at the body
    bool far;         // its centre is far off in the plane: the limb cut along, or the body
};

// The piece across the mirror plane nearest to `p` one move away, if its box is within a step
// and a half and the link of p. A centre further off than that (`far`) is the limb cut along its
// length or the body the limb joins; the start, a point of the surface, is off its first
// section's centre, so `first` allows it.
std::optional<Next> next_section(const MeshSlicer& s, const glm::vec3& p, const Move& m, float step, float link, bool first) {
    const float value = p[m.axis] + m.sign * step;
    std::optional<Next> best;
    float best_d = 0.0f;
    for (const SliceCluster& c : s.slice(m.axis, value, link)) {
        if (c.lo.x > 0.0f || c.hi.x < 0.0f) continue;
        const float d = distance_to_section(c, p, m.axis);
        if (d > 1.5f * step + link || (best && d >= best_d)) continue;
        glm::vec3 centre = c.centre;
        centre.x = 0.0f;
        centre[m.axis] = value;
        glm::vec3 shift = centre - p;
        shift[m.axis] = 0.0f;
        best = Next{centre, section_width(c, m.axis), c.size().x, !first && glm::length(shift) > 1.5f * step + link};
        best_d = d;
    }
    return best;
}

float median(std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

Run run_from(const MeshSlicer& s, const glm::vec3& start, int first, float step, float link, float grow_limit, int max_steps) {
    Run run;
    run.first = first;
    glm::vec3 p = start;
    int last = -1;
    for (int i = 0; i < max_steps; ++i) {
        std::optional<Next> best;
        int chosen = -1;
        bool body = false;
        for (int k = 0; k < static_cast<int>(kMoves.size()); ++k) {
            if (i == 0 && k != first) continue;
            if (last >= 0 && kMoves[k].axis == 1 && kMoves[last].axis == 1 && kMoves[k].sign != kMoves[last].sign) continue;
            const std::optional<Next> n = next_section(s, p, kMoves[k], step, link, i == 0);
            if (!n) continue;
            body = body || (run.thickness.size() >= 2 && n->thickness > grow_limit * median(run.thickness));
            if (!n->far && (!best || n->width < best->width)) best = n, chosen = k;
        }
        if (body) {
            run.joined = true;
            return run;
        }
        if (!best) return run;
        run.widths.push_back(best->width);
        run.thickness.push_back(best->thickness);
        run.line.push_back(best->centre);
        p = best->centre;
        last = chosen;
    }
    return run;
}

}  // namespace

ThinLimb follow_thin_limb(const MeshSlicer& s, const glm::vec3& start, float step, float link, float grow_limit, int max_steps) {
    std::vector<Run> runs;
    for (int k = 0; k < static_cast<int>(kMoves.size()); ++k) runs.push_back(run_from(s, start, k, step, link, grow_limit, max_steps));
    // Towards the body: the joined run through the narrowest sections on average.
    const auto mean = [](const Run& r) {
        float sum = 0.0f;
        for (float w : r.widths) sum += w;
        return r.widths.empty() ? 0.0f : sum / static_cast<float>(r.widths.size());
    };
    const Run* body = nullptr;
    for (const Run& r : runs)
        if (r.joined && !r.line.empty() && (!body || mean(r) < mean(*body))) body = &r;
    ThinLimb limb;
    if (!body) return limb;
    limb.joined = true;
    // Beyond the start: the longest free run going the other way in Y.
    const Run* beyond = nullptr;
    const Move& to_body = kMoves[body->first];
    for (const Run& r : runs) {
        const Move& m = kMoves[r.first];
        if (&r == body || r.joined || m.axis != 1 || (to_body.axis == 1 && m.sign == to_body.sign)) continue;
        if (to_body.axis == 2) continue;  // a limb running forward from the start ends at the start
        if (!beyond || r.line.size() > beyond->line.size()) beyond = &r;
    }
    // The start is the free end itself unless the limb goes on beyond it.
    if (beyond) limb.line.assign(beyond->line.rbegin(), beyond->line.rend());
    else limb.line.push_back({0.0f, start.y, start.z});
    limb.line.insert(limb.line.end(), body->line.begin(), body->line.end());
    return limb;
}

}  // namespace rs
