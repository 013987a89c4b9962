// The tail's line: the hips, then the centres of the tail's sections from its base to its free
// end (follow_thin_limb: a hanging or curled tail is cut across, not along); the tail widgets go
// at the template's arc-length fractions along it.
#include "core/fit/fit_tail.h"

#include "core/fit/follow_thin_limb.h"

#include <cmath>

namespace rs {

bool fit_tail(FitTarget& t, const MeshSlicer& s, const BodyParts& parts, const std::vector<std::string>& chain,
              float base_z) {
    const glm::vec3* tip = nullptr;
    for (const glm::vec3& p : s.positions())
        if (std::isfinite(p.z) && (!tip || p.z < tip->z)) tip = &p;
    const float length = s.bounds().size().z;
    if (!tip || chain.size() < 2 || !(tip->z < base_z)) {
        t.report.notes.push_back("no tail behind the hips: template placement kept");
        return false;
    }
    TrackOptions o;
    o.axis = 2;
    o.step = kTailStepFraction * length;
    o.start = tip->z + o.step;
    o.max_steps = static_cast<int>((base_z - tip->z) / o.step);
    o.link = parts.link;
    o.grow_limit = 2.5f;
    const glm::vec3 seed(0.0f, tip->y, tip->z);
    std::vector<glm::vec3> line{t.at(chain.front())};
    // The tail followed whichever way it runs; failing that (it never met the body), straight
    // forward in Z sections from the rearmost point.
    const ThinLimb limb = follow_thin_limb(s, seed, o.step, o.link, o.grow_limit, 2 * o.max_steps);
    if (limb.joined) {
        line.insert(line.end(), limb.line.rbegin(), limb.line.rend());
    } else {
        const LimbTrack track = track_limb(s, o, seed);
        for (size_t i = track.samples.size(); i-- > 0;) {
            glm::vec3 c = track.samples[i].piece.centre;
            c.x = 0.0f;
            line.push_back(c);
        }
        line.push_back({0.0f, tip->y, tip->z});
    }
    const std::vector<float> f = chain_fractions(t, chain);
    for (size_t i = 1; i < chain.size(); ++i) t.put(chain[i], along_polyline(line, f[i]), kConfidenceMeasured);
    return true;
}

}  // namespace rs
