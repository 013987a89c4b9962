#include "core/fit/snout_line.h"

#include <cmath>

namespace rs {

std::vector<glm::vec3> snout_line(const MeshSlicer& s, const BodyParts& parts, const glm::vec3& chest, float chest_z, float min_y,
                                  const std::function<bool(const SliceCluster&)>& stop) {
    const glm::vec3* nose = nullptr;
    for (const glm::vec3& p : s.positions())
        if (std::isfinite(p.z) && p.y > min_y && (!nose || p.z > nose->z)) nose = &p;
    if (!nose || !(nose->z > chest_z)) return {};
    TrackOptions o;
    o.axis = 2;
    o.step = -kSnoutStepFraction * s.bounds().size().z;
    o.start = nose->z + o.step;
    o.max_steps = static_cast<int>((nose->z - chest_z) / -o.step);
    o.link = parts.link;
    o.grow_limit = 4.0f;
    const LimbTrack track = track_limb(s, o, {0.0f, nose->y, nose->z}, stop);
    std::vector<glm::vec3> line{chest};
    for (size_t i = track.samples.size(); i-- > 0;) line.push_back({0.0f, track.samples[i].piece.centre.y, track.samples[i].value});
    line.push_back({0.0f, nose->y, nose->z});
    return line;
}

}  // namespace rs
